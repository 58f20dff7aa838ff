#include "optimization/nlp/ipopt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <dlfcn.h>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include "framework/common/interruption.h"
#include "optimization/linear_solver/heap_retention_scope.h"
#include "optimization/linear_solver/mumps_ma57_adapter.h"

namespace caper::opt {

namespace {

using Ipopt::Index;
using Ipopt::Number;
using ConstMap = Eigen::Map<const Eigen::VectorXd>;
using Map = Eigen::Map<Eigen::VectorXd>;

// Ipopt treats |bound| >= 1e19 as absent.
double ClampBound(double value) { return std::max(-1e20, std::min(1e20, value)); }

// The Program seen as an Ipopt TNLP. Evaluations forward to the Program, which writes in place.
class ProgramTnlp final : public Ipopt::TNLP {
 public:
  ProgramTnlp(Program& program, const SolverOptions& options, bool exact_hessian,
              SolverResult& result)
      : program_(program), options_(options), exact_hessian_(exact_hessian), result_(result) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = program_.num_variables();
    m = program_.num_constraints();
    nnz_jac_g = static_cast<Index>(program_.jacobian_pattern().size());
    nnz_h_lag = exact_hessian_ ? static_cast<Index>(program_.hessian_pattern().size()) : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = ClampBound(program_.variable_lower()[i]);
      x_u[i] = ClampBound(program_.variable_upper()[i]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = ClampBound(program_.constraint_lower()[i]);
      g_u[i] = ClampBound(program_.constraint_upper()[i]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    const SolverResult* warm = options_.warm_start;
    if (init_x) {
      Map(x, n) = warm != nullptr ? warm->x : program_.InitialValues();
    }
    if (init_z) {
      if (warm == nullptr) return false;
      Map(z_L, n) = warm->lower_bound_multipliers;
      Map(z_U, n) = warm->upper_bound_multipliers;
    }
    if (init_lambda) {
      if (warm == nullptr) return false;
      Map(lambda, m) = warm->constraint_multipliers;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    obj_value = program_.EvaluateCost(ConstMap(x, n));
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Map gradient(grad_f, n);
    program_.EvaluateCostGradient(ConstMap(x, n), gradient);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Map values(g, m);
    program_.EvaluateConstraints(ConstMap(x, n), values);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      const SparsityPattern& pattern = program_.jacobian_pattern();
      for (Index k = 0; k < nele_jac; ++k) {
        iRow[k] = pattern[k].row;
        jCol[k] = pattern[k].col;
      }
      return true;
    }
    Map jacobian(values, nele_jac);
    program_.EvaluateJacobian(ConstMap(x, n), jacobian);
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (!exact_hessian_) return false;
    if (values == nullptr) {
      const SparsityPattern& pattern = program_.hessian_pattern();
      for (Index k = 0; k < nele_hess; ++k) {
        iRow[k] = pattern[k].row;
        jCol[k] = pattern[k].col;
      }
      return true;
    }
    Map hessian(values, nele_hess);
    program_.EvaluateHessian(ConstMap(x, n), obj_factor, ConstMap(lambda, m), hessian);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x = ConstMap(x, n);
    result_.lower_bound_multipliers = ConstMap(z_L, n);
    result_.upper_bound_multipliers = ConstMap(z_U, n);
    result_.constraint_multipliers = ConstMap(lambda, m);
    finalized_ = true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    if (StopRequested()) return false;  // SIGINT or SIGTERM: User_Requested_Stop
    if (!options_.iteration_callback) return true;
    return options_.iteration_callback({iter, obj_value, inf_pr, inf_du});
  }

  // With VariableSet scales (IpoptSolver::Solve then sets nlp_scaling_method user-scaling):
  // Ipopt works with x / scale. Its gradient-based rule for the objective and the constraint
  // rows (scale a function down so that its largest derivative is nlp_scaling_max_gradient at
  // the starting point) is computed here with respect to the scaled variables, because Ipopt
  // 3.11 applies either the user's scaling or its own, not both. Fixed variables (lower ==
  // upper) are left out, as Ipopt removes them before its own rule (fixed_variable_treatment
  // make_parameter, the default).
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    const Eigen::VectorXd scales = program_.VariableScales();
    use_x_scaling = true;
    Map(x_scaling, n) = scales.cwiseInverse();
    const Eigen::VectorXd x0 =
        options_.warm_start != nullptr ? options_.warm_start->x : program_.InitialValues();
    auto down_to = [&](double largest) {
      return largest > max_gradient_ ? std::max(max_gradient_ / largest, min_scaling_) : 1.0;
    };
    const Eigen::ArrayXd free =
        (program_.variable_lower().array() != program_.variable_upper().array()).cast<double>();
    Eigen::VectorXd gradient(n);
    program_.EvaluateCostGradient(x0, gradient);
    obj_scaling =
        down_to((gradient.array() * scales.array() * free).matrix().lpNorm<Eigen::Infinity>());
    const SparsityPattern& pattern = program_.jacobian_pattern();
    Eigen::VectorXd jacobian(static_cast<Eigen::Index>(pattern.size()));
    program_.EvaluateJacobian(x0, jacobian);
    Eigen::VectorXd largest = Eigen::VectorXd::Zero(m);
    for (size_t k = 0; k < pattern.size(); ++k) {
      const double d = std::abs(jacobian[static_cast<Eigen::Index>(k)] * scales[pattern[k].col]) *
                       free[pattern[k].col];
      largest[pattern[k].row] = std::max(largest[pattern[k].row], d);
    }
    use_g_scaling = true;
    for (Index i = 0; i < m; ++i) g_scaling[i] = down_to(largest[i]);
    return true;
  }

  void SetGradientScalingRule(double max_gradient, double min_scaling) {
    max_gradient_ = max_gradient;
    min_scaling_ = min_scaling;
  }

  bool finalized() const { return finalized_; }

 private:
  Program& program_;
  const SolverOptions& options_;
  bool exact_hessian_;
  SolverResult& result_;
  bool finalized_ = false;
  double max_gradient_ = 100.0;  // Ipopt's nlp_scaling_max_gradient default
  double min_scaling_ = 1e-8;    // Ipopt's nlp_scaling_min_value default
};

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown";
}

SolverStatus ToSolverStatus(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolverStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      return SolverStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolverStatus::kInfeasible;
    case Ipopt::User_Requested_Stop:
      return SolverStatus::kUserStop;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolverStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolverStatus::kMaxTime;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      return SolverStatus::kInvalidProblem;
    default:
      return SolverStatus::kNumericalFailure;
  }
}

void SetOption(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  if (!app.Options()->SetStringValue(name, value)) {
    throw std::invalid_argument("IpoptSolver: option '" + name + "' rejected value '" + value +
                                "'");
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name, int value) {
  if (!app.Options()->SetIntegerValue(name, value)) {
    throw std::invalid_argument("IpoptSolver: option '" + name + "' rejected value " +
                                std::to_string(value));
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name, double value) {
  if (!app.Options()->SetNumericValue(name, value)) {
    throw std::invalid_argument("IpoptSolver: option '" + name + "' rejected value " +
                                std::to_string(value));
  }
}

void CheckWarmStart(const Program& program, const SolverResult& warm) {
  const Eigen::Index n = program.num_variables();
  const Eigen::Index m = program.num_constraints();
  if (warm.x.size() != n || warm.lower_bound_multipliers.size() != n ||
      warm.upper_bound_multipliers.size() != n || warm.constraint_multipliers.size() != m) {
    throw std::invalid_argument("IpoptSolver: warm start has x of size " +
                                std::to_string(warm.x.size()) + " and " +
                                std::to_string(warm.constraint_multipliers.size()) +
                                " constraint multipliers, the program has " + std::to_string(n) +
                                " variables and " + std::to_string(m) + " constraints");
  }
}

template <class T>
T OptionOr(const std::map<std::string, T>& options, const std::string& name, T fallback) {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

// The MA57 adapter's MUMPS settings from the pass-through names of Ipopt's MUMPS interface.
MumpsMa57Settings MumpsSettings(const SolverOptions& options) {
  MumpsMa57Settings s;
  s.ordering = OptionOr(options.int_options, "mumps_pivot_order", s.ordering);
  s.scaling = OptionOr(options.int_options, "mumps_scaling", s.scaling);
  s.permuting_scaling =
      OptionOr(options.int_options, "mumps_permuting_scaling", s.permuting_scaling);
  s.memory_percent = OptionOr(options.int_options, "mumps_mem_percent", s.memory_percent);
  return s;
}

// OpenBLAS reads OPENBLAS_NUM_THREADS when it loads, before main; its setter is looked up at run
// time so that another BLAS (or none found by that name) leaves the threads alone.
void UseOneBlasThread() {
  using SetThreads = void (*)(int);
  if (void* symbol = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) {
    reinterpret_cast<SetThreads>(symbol)(1);
  }
}

}  // namespace

SolverResult IpoptSolver::Solve(Program& program, const SolverOptions& options) {
  program.SetEvaluationThreads(options.evaluation_threads);
  program.Build();
  if (options.single_threaded_blas) UseOneBlasThread();
  const bool exact_hessian = options.hessian == HessianMode::kExact ||
                             (options.hessian == HessianMode::kAuto && program.HasExactHessian());
  if (exact_hessian && !program.HasExactHessian()) {
    throw std::invalid_argument(
        "IpoptSolver: HessianMode::kExact but not every block of the program has a Hessian");
  }
  if (options.warm_start != nullptr) CheckWarmStart(program, *options.warm_start);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetOption(*app, "sb", std::string("yes"));
  SetOption(*app, "print_level", options.print_level);
  SetOption(*app, "tol", options.tolerance);
  SetOption(*app, "max_iter", options.max_iterations);
  // Ipopt's own test of the unscaled violation (default 1e-4) must be at least as strict as the
  // one `success` applies afterwards, or a "solved" run can fail that check by a hair.
  SetOption(*app, "constr_viol_tol", 0.5 * options.constraint_tolerance);
  if (options.max_wall_time_s > 0.0) SetOption(*app, "max_cpu_time", options.max_wall_time_s);
  if (!exact_hessian) SetOption(*app, "hessian_approximation", std::string("limited-memory"));
  const bool scaled = (program.VariableScales().array() != 1.0).any();
  if (scaled) SetOption(*app, "nlp_scaling_method", std::string("user-scaling"));
  if (options.warm_start != nullptr) {
    SetOption(*app, "warm_start_init_point", std::string("yes"));
    SetOption(*app, "warm_start_bound_push", 1e-9);
    SetOption(*app, "warm_start_mult_bound_push", 1e-9);
  }
  // MUMPS through the MA57 adapter, whose instances live in this session (also for a
  // pass-through `linear_solver ma57`). MC19, the loader's default system scaling, is not in the
  // adapter (MUMPS scales for itself).
  std::optional<HeapRetentionScope> heap_retention;  // ends after the session's MUMPS instances
  if (options.retain_factorization_memory) heap_retention.emplace();
  MumpsMa57Session mumps_session(MumpsSettings(options));
  if (options.linear_solver == IpoptLinearSolver::kMumpsAllColumns &&
      options.string_options.count("linear_solver") == 0) {
    const double pivtol = OptionOr(options.double_options, "mumps_pivtol", 1e-6);
    const double pivtolmax =
        std::max(pivtol, OptionOr(options.double_options, "mumps_pivtolmax", 0.1));
    if (!(pivtol > 0.0 && pivtolmax < 1.0)) {  // MA57's ranges are open
      throw std::invalid_argument(
          "IpoptSolver: mumps_pivtol and mumps_pivtolmax must be in (0, 1) with MUMPS through "
          "MA57 (SolverOptions::linear_solver kMumpsAllColumns), got " +
          std::to_string(pivtol) + " and " + std::to_string(pivtolmax));
    }
    SetOption(*app, "linear_solver", std::string("ma57"));
    SetOption(*app, "linear_system_scaling", std::string("none"));
    SetOption(*app, "ma57_pivtol", pivtol);
    SetOption(*app, "ma57_pivtolmax", pivtolmax);
  }
  for (const auto& [name, value] : options.string_options) SetOption(*app, name, value);
  for (const auto& [name, value] : options.int_options) SetOption(*app, name, value);
  for (const auto& [name, value] : options.double_options) SetOption(*app, name, value);

  SolverResult result;
  const auto start = std::chrono::steady_clock::now();
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  bool finalized = false;
  if (status == Ipopt::Solve_Succeeded) {
    Ipopt::SmartPtr<ProgramTnlp> tnlp = new ProgramTnlp(program, options, exact_hessian, result);
    double max_gradient = 100.0, min_scaling = 1e-8;
    app->Options()->GetNumericValue("nlp_scaling_max_gradient", max_gradient, "");
    app->Options()->GetNumericValue("nlp_scaling_min_value", min_scaling, "");
    tnlp->SetGradientScalingRule(max_gradient, min_scaling);
    status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp)));
    finalized = tnlp->finalized();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  result.status = ToSolverStatus(status);
  result.backend_status = std::string("Ipopt: ") + IpoptStatusName(status);
  result.kkt_factorizations = mumps_session.factorizations();
  result.kkt_solve_calls = mumps_session.solve_calls();
  result.kkt_solved_columns = mumps_session.solved_columns();
  if (!finalized) {
    result.x = options.warm_start != nullptr ? options.warm_start->x : program.InitialValues();
  }
  result.objective = program.EvaluateCost(result.x);
  result.max_constraint_violation = program.MaxConstraintViolation(result.x);
  result.success =
      (result.status == SolverStatus::kSolved || result.status == SolverStatus::kAcceptable) &&
      result.max_constraint_violation <= options.constraint_tolerance;
  if (!mumps_session.first_error().empty()) {  // Ipopt may have gone on past it: not a success
    result.backend_status += " (" + mumps_session.first_error() + ")";
    result.success = false;
  }
  return result;
}

}  // namespace caper::opt
