#pragma once

#include <string>

#include "optimization/nlp/solver_result.h"

namespace caper::opt {

/// How the SRB timing solve went. `success` is the solver's success (converged, constraints
/// within tolerance) and the SO(3) check passed; a plan with success == false must not be used.
struct SrbSolveReport {
  SolverStatus status = SolverStatus::kInvalidProblem;
  std::string backend_status;
  bool success = false;
  int iterations = 0;
  double solve_time_s = 0.0;
  double objective = 0.0;
  double max_constraint_violation = 0.0;
  /// max_k ‖R_kᵀR_k - I‖₂ over the knots.
  double max_so3_error = 0.0;
  /// The largest allowed value of that error: 1e-6 with the exact exponential; with eq. (3), the
  /// accumulated θ⁶/72 per step (e_{k+1} <= (1 + δ_k) e_k + δ_k, δ_k = θ_k⁶/72) plus 1e-6.
  double so3_error_bound = 0.0;
  bool so3_ok = false;
  bool exact_hessian = true;
  bool taylor_exponential = false;
  int num_variables = 0;
  int num_constraints = 0;
  int num_intervals = 0;
  /// Answered by a plan cache, not solved now (never saved with the plan).
  bool from_cache = false;
};

}  // namespace caper::opt
