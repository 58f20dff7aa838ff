#include "optimization/nlp/nlopt_solver.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace caper::opt {

namespace {

// Evaluates g and its dense Jacobian once per point for both constraint callbacks.
struct NloptContext {
  Program* program = nullptr;
  const SolverOptions* options = nullptr;
  nlopt::opt* optimizer = nullptr;
  std::vector<int> equality_rows;
  std::vector<int> inequality_rows;     // row of g
  std::vector<double> inequality_sign;  // +1: g - u <= 0, -1: l - g <= 0
  Eigen::VectorXd g, jacobian_values, gradient, cached_x;
  Eigen::MatrixXd jacobian;  // m × n dense
  bool cache_valid = false;
  int evaluations = 0;
  bool stopped_by_user = false;

  void Update(const double* x) {
    const int n = program->num_variables();
    if (cache_valid && std::memcmp(cached_x.data(), x, sizeof(double) * n) == 0) return;
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    program->EvaluateConstraints(xv, g);
    program->EvaluateJacobian(xv, jacobian_values);
    jacobian.setZero();
    const SparsityPattern& pattern = program->jacobian_pattern();
    for (size_t k = 0; k < pattern.size(); ++k) {
      jacobian(pattern[k].row, pattern[k].col) += jacobian_values[static_cast<Eigen::Index>(k)];
    }
    cached_x = xv;
    cache_valid = true;
  }
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto& context = *static_cast<NloptContext*>(data);
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  const double f = context.program->EvaluateCost(xv);
  ++context.evaluations;
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd> gradient(grad, n);
    context.program->EvaluateCostGradient(xv, gradient);
    if (context.options->iteration_callback) {
      context.Update(x);
      const double violation = context.program->MaxConstraintViolation(xv, context.g);
      if (!context.options->iteration_callback({context.evaluations, f, violation, 0.0})) {
        context.stopped_by_user = true;
        context.optimizer->force_stop();
      }
    }
  }
  return f;
}

void Equalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& context = *static_cast<NloptContext*>(data);
  context.Update(x);
  for (unsigned i = 0; i < m; ++i) {
    const int row = context.equality_rows[i];
    result[i] = context.g[row] - context.program->constraint_lower()[row];
    if (grad != nullptr) {
      for (unsigned j = 0; j < n; ++j) grad[i * n + j] = context.jacobian(row, j);
    }
  }
}

void Inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                  void* data) {
  auto& context = *static_cast<NloptContext*>(data);
  context.Update(x);
  for (unsigned i = 0; i < m; ++i) {
    const int row = context.inequality_rows[i];
    const double sign = context.inequality_sign[i];
    const double bound = sign > 0 ? context.program->constraint_upper()[row]
                                  : context.program->constraint_lower()[row];
    result[i] = sign * (context.g[row] - bound);
    if (grad != nullptr) {
      for (unsigned j = 0; j < n; ++j) grad[i * n + j] = sign * context.jacobian(row, j);
    }
  }
}

void ApplyOption(nlopt::opt& opt, const std::string& name, double value) {
  if (name == "ftol_rel") {
    opt.set_ftol_rel(value);
  } else if (name == "ftol_abs") {
    opt.set_ftol_abs(value);
  } else if (name == "xtol_rel") {
    opt.set_xtol_rel(value);
  } else if (name == "xtol_abs") {
    opt.set_xtol_abs(value);
  } else if (name == "stopval") {
    opt.set_stopval(value);
  } else if (name == "maxtime") {
    opt.set_maxtime(value);
  } else if (name == "initial_step") {
    opt.set_initial_step(value);
  } else {
    throw std::invalid_argument("NloptSolver: unknown double option '" + name + "'");
  }
}

void ApplyOption(nlopt::opt& opt, const std::string& name, int value) {
  if (name == "maxeval") {
    opt.set_maxeval(value);
  } else if (name == "vector_storage") {
    opt.set_vector_storage(static_cast<unsigned>(value));
  } else {
    throw std::invalid_argument("NloptSolver: unknown int option '" + name + "'");
  }
}

}  // namespace

NloptSolver::NloptSolver(nlopt::algorithm algorithm) : algorithm_(algorithm) {
  if (algorithm != nlopt::LD_SLSQP && algorithm != nlopt::LD_MMA && algorithm != nlopt::LD_CCSAQ) {
    throw std::invalid_argument(std::string("NloptSolver: algorithm ") +
                                nlopt::algorithm_name(algorithm) +
                                " is not supported (LD_SLSQP, LD_MMA, LD_CCSAQ are)");
  }
}

SolverResult NloptSolver::Solve(Program& program, const SolverOptions& options) {
  program.SetEvaluationThreads(options.evaluation_threads);
  program.Build();
  const int n = program.num_variables();
  const int m = program.num_constraints();
  if (options.warm_start != nullptr && options.warm_start->x.size() != n) {
    throw std::invalid_argument("NloptSolver: warm start has x of size " +
                                std::to_string(options.warm_start->x.size()) +
                                ", the program has " + std::to_string(n) + " variables");
  }
  if (!options.string_options.empty()) {
    throw std::invalid_argument("NloptSolver: unknown string option '" +
                                options.string_options.begin()->first + "'");
  }

  NloptContext context;
  context.program = &program;
  context.options = &options;
  context.g.resize(m);
  context.jacobian_values.resize(static_cast<Eigen::Index>(program.jacobian_pattern().size()));
  context.jacobian.resize(m, n);
  context.cached_x.resize(n);
  for (int i = 0; i < m; ++i) {
    const double lower = program.constraint_lower()[i];
    const double upper = program.constraint_upper()[i];
    if (lower == upper) {
      context.equality_rows.push_back(i);
      continue;
    }
    if (std::isfinite(upper)) {
      context.inequality_rows.push_back(i);
      context.inequality_sign.push_back(1.0);
    }
    if (std::isfinite(lower)) {
      context.inequality_rows.push_back(i);
      context.inequality_sign.push_back(-1.0);
    }
  }
  if (!context.equality_rows.empty() && algorithm_ != nlopt::LD_SLSQP) {
    throw std::invalid_argument(std::string("NloptSolver: ") + nlopt::algorithm_name(algorithm_) +
                                " does not support the " +
                                std::to_string(context.equality_rows.size()) +
                                " equality constraints of this program");
  }

  nlopt::opt opt(algorithm_, static_cast<unsigned>(n));
  context.optimizer = &opt;
  std::vector<double> lower(program.variable_lower().data(), program.variable_lower().data() + n);
  std::vector<double> upper(program.variable_upper().data(), program.variable_upper().data() + n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(Objective, &context);
  if (!context.equality_rows.empty()) {
    opt.add_equality_mconstraint(
        Equalities, &context,
        std::vector<double>(context.equality_rows.size(), options.constraint_tolerance * 1e-2));
  }
  if (!context.inequality_rows.empty()) {
    opt.add_inequality_mconstraint(
        Inequalities, &context,
        std::vector<double>(context.inequality_rows.size(), options.constraint_tolerance * 1e-2));
  }
  opt.set_ftol_rel(options.tolerance);
  opt.set_xtol_rel(options.tolerance);
  opt.set_maxeval(options.max_iterations);
  if (options.max_wall_time_s > 0.0) opt.set_maxtime(options.max_wall_time_s);
  for (const auto& [name, value] : options.double_options) ApplyOption(opt, name, value);
  for (const auto& [name, value] : options.int_options) ApplyOption(opt, name, value);

  Eigen::VectorXd x0 =
      options.warm_start != nullptr ? options.warm_start->x : program.InitialValues();
  // NLopt requires a start inside the box.
  x0 = x0.cwiseMax(program.variable_lower()).cwiseMin(program.variable_upper());
  std::vector<double> x(x0.data(), x0.data() + n);

  SolverResult result;
  const auto start = std::chrono::steady_clock::now();
  double f = 0.0;
  std::string outcome;
  try {
    const nlopt::result code = opt.optimize(x, f);
    switch (code) {
      case nlopt::MAXEVAL_REACHED:
        result.status = SolverStatus::kMaxIterations;
        outcome = "MAXEVAL_REACHED";
        break;
      case nlopt::MAXTIME_REACHED:
        result.status = SolverStatus::kMaxTime;
        outcome = "MAXTIME_REACHED";
        break;
      default:
        result.status = SolverStatus::kSolved;
        outcome = code == nlopt::FTOL_REACHED      ? "FTOL_REACHED"
                  : code == nlopt::XTOL_REACHED    ? "XTOL_REACHED"
                  : code == nlopt::STOPVAL_REACHED ? "STOPVAL_REACHED"
                                                   : "SUCCESS";
        break;
    }
  } catch (const nlopt::forced_stop&) {
    result.status =
        context.stopped_by_user ? SolverStatus::kUserStop : SolverStatus::kNumericalFailure;
    outcome = "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    result.status = SolverStatus::kAcceptable;
    outcome = "ROUNDOFF_LIMITED";
  } catch (const std::invalid_argument& e) {
    result.status = SolverStatus::kInvalidProblem;
    outcome = std::string("INVALID_ARGS (") + e.what() + ")";
  } catch (const std::exception& e) {
    result.status = SolverStatus::kNumericalFailure;
    outcome = std::string("FAILURE (") + e.what() + ")";
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  result.iterations = context.evaluations;
  result.objective = program.EvaluateCost(result.x);
  result.max_constraint_violation = program.MaxConstraintViolation(result.x);
  result.backend_status =
      std::string("NLopt ") + nlopt::algorithm_name(algorithm_) + ": " + outcome;
  const bool converged =
      result.status == SolverStatus::kSolved || result.status == SolverStatus::kAcceptable;
  if (converged && result.max_constraint_violation > options.constraint_tolerance) {
    // NLopt has no infeasibility detection: a converged run at a violating point is infeasible.
    result.status = SolverStatus::kInfeasible;
    result.backend_status +=
        " (constraints violated by " + std::to_string(result.max_constraint_violation) + ")";
  }
  result.success =
      (result.status == SolverStatus::kSolved || result.status == SolverStatus::kAcceptable) &&
      result.max_constraint_violation <= options.constraint_tolerance;
  return result;
}

}  // namespace caper::opt
