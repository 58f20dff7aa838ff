#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/constraint_set.h"
#include "optimization/nlp/cost_term.h"
#include "optimization/nlp/evaluation_stats.h"
#include "optimization/nlp/sparsity.h"
#include "optimization/nlp/thread_team.h"
#include "optimization/nlp/variable_set.h"

namespace caper::opt {

/// A nonlinear program composed of blocks:
///
///   min_x  Σ_c f_c(x)   s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u,
///
/// where x stacks the variable sets in the order they were added and g stacks the constraint
/// sets in the order they were added. Build() assigns the index ranges, resolves the variable
/// set names of every block, and fixes the sparsity of the constraint Jacobian and of the lower
/// triangle of the Lagrangian Hessian  obj_factor·∇²f + Σ λ_i ∇²g_i  (the latter only when
/// every block provides its Hessian; otherwise a solver must approximate it).
///
/// Evaluations after Build() do not allocate: blocks whose variable sets are contiguous and in
/// order in x see a view of x; the others see a preallocated gathered copy. Jacobian and
/// Hessian values are written in place, each block into its own slice, in declared order;
/// duplicate (row, col) entries add up (Ipopt's convention).
///
/// With SetEvaluationThreads(n > 1) the blocks of one evaluation run on n threads (a
/// ThreadTeam), the slowest of the previous call first. A block runs on one thread at a time and
/// writes only its own slice, and the cost values and gradients are summed afterwards in
/// declared order, so every result is bit for bit the one of a single thread. Blocks may share
/// only immutable data (or thread_local workspaces) with each other. An exception a block throws
/// reaches the caller (on several threads, once the other blocks of that evaluation have run).
///
/// Solvers call Build() at the start of every solve, so blocks added and bounds or initial
/// guesses changed since the last solve take effect. Evaluating before Build() throws
/// std::logic_error.
class Program {
 public:
  Program() = default;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  /// Throws std::invalid_argument if a variable set of that name exists.
  VariableSet& AddVariableSet(VariableSet set);
  /// Throws std::invalid_argument if the pointer is null or the name exists.
  template <class T>
  T& AddConstraintSet(std::unique_ptr<T> set) {
    static_assert(std::is_base_of_v<ConstraintSet, T>);
    T& ref = *set;
    AddConstraintSetImpl(std::move(set));
    return ref;
  }
  /// Throws std::invalid_argument if the pointer is null or the name exists.
  template <class T>
  T& AddCostTerm(std::unique_ptr<T> term) {
    static_assert(std::is_base_of_v<CostTerm, T>);
    T& ref = *term;
    AddCostTermImpl(std::move(term));
    return ref;
  }

  /// Throws std::invalid_argument naming the set if there is none.
  VariableSet& variable_set(const std::string& name);
  const VariableSet& variable_set(const std::string& name) const;
  const std::vector<std::unique_ptr<VariableSet>>& variable_sets() const { return variables_; }
  const std::vector<std::unique_ptr<ConstraintSet>>& constraint_sets() const {
    return constraints_;
  }
  const std::vector<std::unique_ptr<CostTerm>>& cost_terms() const { return costs_; }

  /// The number of threads evaluations use: n >= 1, or 0 for one per core this process may run
  /// on (sched_getaffinity); never more than the largest number of blocks of one evaluation.
  /// Default 1. Takes effect at the next Build(); IpoptSolver and NloptSolver set it from
  /// SolverOptions::evaluation_threads. Throws std::invalid_argument if n < 0.
  void SetEvaluationThreads(int n);
  /// The threads evaluations use since the last Build() (0 before the first).
  int evaluation_threads() const { return threads_; }
  /// Wall time and calls of the evaluations since the last Build().
  const EvaluationStats& evaluation_stats() const { return stats_; }

  /// Resolves names and builds patterns and buffers. Throws std::invalid_argument if a block
  /// reads an unknown variable set, or declares a pattern entry out of range (naming the block).
  void Build();

  int num_variables() const { return num_variables_; }
  int num_constraints() const { return num_constraints_; }
  /// Offset of a variable set in x / of a constraint set in g. Throws std::invalid_argument.
  int VariableOffset(const std::string& name) const;
  int ConstraintOffset(const std::string& name) const;

  const Eigen::VectorXd& variable_lower() const { return x_lower_; }
  const Eigen::VectorXd& variable_upper() const { return x_upper_; }
  const Eigen::VectorXd& constraint_lower() const { return g_lower_; }
  const Eigen::VectorXd& constraint_upper() const { return g_upper_; }
  /// The stacked initial guesses of the variable sets.
  Eigen::VectorXd InitialValues() const;
  /// The stacked typical magnitudes of the variable sets (VariableSet::scale).
  Eigen::VectorXd VariableScales() const;
  /// Writes x back into the variable sets' initial guesses (e.g. to warm start a later solve).
  void SetInitialValues(const Eigen::VectorXd& x);
  /// The part of x that belongs to the named variable set.
  Eigen::VectorXd Values(const Eigen::VectorXd& x, const std::string& variable_set) const;

  double EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x);
  void EvaluateCostGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> gradient);
  void EvaluateConstraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::VectorXd> g);

  /// Global (row, col) of every Jacobian value, fixed by Build().
  const SparsityPattern& jacobian_pattern() const { return jacobian_pattern_; }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> values);

  /// True when every cost and constraint set provides its Hessian.
  bool HasExactHessian() const { return has_exact_hessian_; }
  /// Lower triangle (row >= col) of the Lagrangian Hessian, fixed by Build(); empty if
  /// !HasExactHessian().
  const SparsityPattern& hessian_pattern() const { return hessian_pattern_; }
  /// Values of obj_factor·∇²f + Σ λ_i ∇²g_i. Throws std::logic_error if !HasExactHessian().
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x, double obj_factor,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values);

  /// Worst violation of any constraint or variable bound at x (0 if feasible).
  double MaxConstraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// The same, given g(x) already evaluated.
  double MaxConstraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& g) const;

  /// The local input vector of a block at x (allocates: for checks and tests).
  Eigen::VectorXd LocalValues(const ConstraintSet& set, const Eigen::VectorXd& x) const;
  Eigen::VectorXd LocalValues(const CostTerm& term, const Eigen::VectorXd& x) const;

 private:
  // Where a block's x_local lives in x.
  struct Layout {
    std::vector<int> to_global;  // local column -> global column
    int contiguous_offset = -1;  // >= 0 when x_local is x.segment(offset, size)
  };
  struct ConstraintBlock {
    Layout layout;
    int row_offset = 0;
    int jacobian_offset = 0, jacobian_count = 0;
    int hessian_offset = 0, hessian_count = 0;
  };
  struct CostBlock {
    Layout layout;
    int hessian_offset = 0, hessian_count = 0;
    double value = 0.0;              // this term's f at the last EvaluateCost
    Eigen::VectorXd local_gradient;  // this term's gradient at the last EvaluateCostGradient
  };
  // The order blocks start in when run on several threads: the slowest at the last call first.
  struct Schedule {
    std::vector<int> order;
    std::vector<double> seconds;
    void Reset(int blocks);
  };

  // One field of every variable set, stacked in x's order.
  Eigen::VectorXd Stacked(const Eigen::VectorXd& (VariableSet::*field)() const) const;
  void AddConstraintSetImpl(std::unique_ptr<ConstraintSet> set);
  void AddCostTermImpl(std::unique_ptr<CostTerm> term);
  Layout MakeLayout(const std::string& block, const std::vector<std::string>& sets) const;
  void RequireBuilt(const char* what) const;
  void RequireSize(const char* what, Eigen::Index size, Eigen::Index expected) const;
  // x_local of a block: a view of x, or the gathered copy in the thread's buffer.
  Eigen::Ref<const Eigen::VectorXd> Local(const Layout& layout,
                                          const Eigen::Ref<const Eigen::VectorXd>& x, int thread);
  // Calls task(block, thread) for every block of the schedule (see the class comment).
  template <class Task>
  void RunBlocks(Schedule& schedule, const Task& task);

  std::vector<std::unique_ptr<VariableSet>> variables_;
  std::vector<std::unique_ptr<ConstraintSet>> constraints_;
  std::vector<std::unique_ptr<CostTerm>> costs_;

  bool built_ = false;
  int num_variables_ = 0;
  int num_constraints_ = 0;
  std::vector<int> variable_offsets_;
  std::vector<ConstraintBlock> constraint_blocks_;
  std::vector<CostBlock> cost_blocks_;
  Eigen::VectorXd x_lower_, x_upper_, g_lower_, g_upper_;
  SparsityPattern jacobian_pattern_;
  SparsityPattern hessian_pattern_;
  bool has_exact_hessian_ = false;
  int requested_threads_ = 1;
  int threads_ = 0;
  std::vector<Eigen::VectorXd> local_x_;  // a gather buffer per thread, largest block size
  Schedule value_schedule_, cost_schedule_, jacobian_schedule_, gradient_schedule_,
      hessian_schedule_;  // the Hessian's: the constraint sets, then the cost terms
  EvaluationStats stats_;
  std::unique_ptr<ThreadTeam> team_;  // when threads_ > 1
};

}  // namespace caper::opt
