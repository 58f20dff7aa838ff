#pragma once

#include <vector>

#include <Eigen/Core>

#include "optimization/qp/dense_qp.h"
#include "optimization/qp/dense_qp_solution.h"

namespace caper::opt {

/// Dense strictly convex QP solver (see DenseQp for the problem), for small problems (up to
/// ~50 variables) solved at controller rates. No QP library is packaged in Debian's registry
/// (OSQP, qpOASES, quadprog, ProxSuite and HiGHS are all absent), so this is written here.
///
/// Method: the dual active-set method of Goldfarb and Idnani (Math. Programming 27, 1983).
/// Start at the unconstrained minimum x = -H⁻¹g, which is dual feasible; repeatedly pick the
/// most violated constraint and add it, moving x along the primal direction z and the
/// multipliers along the dual direction r; a partial step drops the active constraint whose
/// multiplier reaches zero first. Every iterate is optimal for the QP restricted to its active
/// set, so no feasible start is needed, and a violated constraint that cannot be added (t = ∞)
/// proves infeasibility. The factorization kept is J = L⁻ᵀQ with H = LLᵀ and L⁻¹N = Q[R; 0]
/// (N the active normals), updated by Givens rotations: O(n²) per change of the active set.
///
/// Equalities are added first and never dropped; an equality that depends linearly on the
/// previous ones is skipped if consistent, else the problem is infeasible. Duplicated or
/// dependent inequalities are handled the same way (skipped while satisfied).
///
/// Warm start: with `warm_start` on, a solve of a problem with the same dimensions starts from
/// the active set of the last optimal solve: those constraints are factorized, the multipliers
/// of the equality-constrained problem computed, and constraints with negative multipliers
/// dropped (one at a time) before the usual iteration. With the right active set the loop
/// then does nothing.
///
/// H only positive semidefinite: set `regularization` > 0; H + regularization·I is factorized
/// and the solution is that of the regularized problem. A failed Cholesky gives kNonConvex.
///
/// Memory: all workspace is allocated at construction for the given maximum sizes; Solve()
/// does not allocate (the solution's vectors are resized only when the problem's sizes change).
class DenseQpSolver {
 public:
  struct Options {
    int max_iterations = 1000;
    /// A constraint counts as violated when its slack, divided by the row norm, is below
    /// -feasibility_tolerance.
    double feasibility_tolerance = 1e-9;
    /// Relative size of the part of a new normal outside the span of the active normals below
    /// which it counts as linearly dependent.
    double dependence_tolerance = 1e-10;
    double regularization = 0.0;
    bool warm_start = true;
  };

  /// Throws std::invalid_argument if a maximum is negative.
  DenseQpSolver(int max_variables, int max_equalities, int max_inequalities);
  DenseQpSolver(int max_variables, int max_equalities, int max_inequalities, Options options);

  /// Solves qp into solution and returns solution.status. Throws std::invalid_argument if the
  /// problem exceeds the maximum sizes given at construction or its parts have inconsistent
  /// sizes (naming the part), or a bound pair has lower > upper.
  QpStatus Solve(const DenseQp& qp, DenseQpSolution& solution);

  /// Forget the last active set (the next solve starts cold).
  void ResetWarmStart() { warm_count_ = -1; }
  const Options& options() const { return options_; }
  void set_options(const Options& options) { options_ = options; }

 private:
  // Constraint ids: [0, me) equalities, [me, me+mi) inequality rows, then n lower bounds and
  // n upper bounds. Each is written as nᵀx >= b (= b for equalities).
  enum class Kind { kEquality, kRow, kLower, kUpper };
  Kind KindOf(int id) const;
  int IndexOf(int id) const;
  bool IsFinite(const DenseQp& qp, int id) const;
  double Slack(const DenseQp& qp, int id) const;
  double Rhs(const DenseQp& qp, int id) const;
  void ComputeD(const DenseQp& qp, int id);
  bool Factorize(const DenseQp& qp);
  // Adds the constraint whose d = Jᵀn is in d_ (rotates d_ and J).
  void AddToFactorization(int id);
  void DropFromFactorization(int position);
  bool IsDependent() const;
  // x and u for the equality-constrained problem of the current active set.
  void SolveActiveSetProblem(const DenseQp& qp);
  void Validate(const DenseQp& qp) const;
  void WriteSolution(const DenseQp& qp, QpStatus status, int iterations, DenseQpSolution& solution);

  int max_n_, max_eq_, max_in_;
  Options options_;
  int n_ = 0, me_ = 0, mi_ = 0;
  int q_ = 0;  // active constraints
  Eigen::MatrixXd J_, R_, L_;
  Eigen::VectorXd x_, d_, z_, r_, u_, work_, row_norm_;
  std::vector<int> active_;      // id at each active position
  std::vector<char> is_active_;  // by id
  std::vector<int> skipped_equalities_;
  int num_skipped_ = 0;
  std::vector<int> warm_active_;
  int warm_count_ = -1;  // -1: no warm start available
  int warm_n_ = -1, warm_me_ = -1, warm_mi_ = -1;
};

}  // namespace caper::opt
