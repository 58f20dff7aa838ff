#pragma once

#include <string>

#include <Eigen/Core>

namespace caper::opt {

/// How a solve ended, common to all back ends (the back end's own status is kept as text).
enum class SolverStatus {
  kSolved,            // converged to the requested tolerance
  kAcceptable,        // converged to the back end's looser "acceptable" tolerance
  kInfeasible,        // the back end (or our final check) found the constraints infeasible
  kMaxIterations,     // iteration or evaluation limit reached
  kMaxTime,           // time limit reached
  kUserStop,          // the iteration callback asked to stop
  kNumericalFailure,  // step computation, restoration, round-off or NaN trouble
  kInvalidProblem,    // the back end rejected the problem or an option
};

/// Short name of a status ("solved", "infeasible", ...).
const char* ToString(SolverStatus status);

/// The outcome of Solver::Solve. Everything here is filled even when the solve failed: the last
/// iterate and its objective and violation are reported, never hidden.
struct SolverResult {
  SolverStatus status = SolverStatus::kInvalidProblem;
  std::string backend_status;  // e.g. "Ipopt: Infeasible_Problem_Detected"
  bool success = false;        // kSolved or kAcceptable, and the violation within tolerance
  int iterations = 0;          // Ipopt iterations; NLopt objective evaluations
  double wall_time_s = 0.0;
  double objective = 0.0;
  /// Worst violation of constraint and variable bounds at x, computed by the Program.
  double max_constraint_violation = 0.0;
  Eigen::VectorXd x;
  /// Lagrange multipliers of the constraints (size m) and of the variable bounds (size n each,
  /// nonnegative). Sign convention (Ipopt's): ∇f + Jᵀλ - z_lower + z_upper = 0 at a solution.
  /// Empty when the back end does not provide them (NLopt).
  Eigen::VectorXd constraint_multipliers;
  Eigen::VectorXd lower_bound_multipliers;
  Eigen::VectorXd upper_bound_multipliers;
  /// Ipopt with MUMPS through the MA57 adapter: KKT factorizations, solve calls and the columns
  /// they solved (several per call). Zero otherwise.
  long kkt_factorizations = 0;
  long kkt_solve_calls = 0;
  long kkt_solved_columns = 0;
};

}  // namespace caper::opt
