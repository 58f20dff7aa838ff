#pragma once

#include <string>

namespace caper::opt {

/// How the full-body plan was made. A plan with a non-empty `failure` must not be tracked; a plan
/// not made by the optimization (by hand, by kinematics) has none.
struct FullBodySolveReport {
  std::string failure;        ///< "" or why the plan failed (the solver's status and iterations)
  std::string status = "ok";  ///< the back end's status ("ok" when not solved)
  double solve_time_s = 0.0;
  int iterations = 0;
  double objective = 0.0;
  double max_constraint_violation = 0.0;
  /// Worst residual of (4) and of the knot step, recomputed from the plan.
  double max_dynamics_residual = 0.0;
  double derivative_time_s = 0.0;  ///< in the program's first derivatives during the solve
  double value_time_s = 0.0;       ///< in the program's values
  bool from_cache = false;         ///< answered by a PlanCache, not solved now (never saved)
};

}  // namespace caper::opt
