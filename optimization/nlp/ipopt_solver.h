#pragma once

#include "optimization/nlp/solver.h"

namespace caper::opt {

/// Ipopt 3.11 (interior point, MUMPS linear solver) through its TNLP interface.
///
/// Mapping of the common options: tolerance -> `tol`, max_iterations -> `max_iter`,
/// max_wall_time_s -> `max_cpu_time` (Ipopt 3.11 only limits CPU time), print_level ->
/// `print_level`, HessianMode::kLimitedMemory (or kAuto without exact Hessians) ->
/// `hessian_approximation limited-memory`. A warm start sets `warm_start_init_point yes` and
/// small bound pushes, and hands Ipopt the previous x, λ, z_L and z_U. The pass-through maps
/// are applied last, so they win. The banner is suppressed (`sb yes`).
///
/// The linear solver (SolverOptions::linear_solver): by default MUMPS through Ipopt's MA57
/// interface (`linear_solver ma57`, `linear_system_scaling none`, ma57_pivtol from mumps_pivtol
/// or 1e-6, ma57_pivtolmax from mumps_pivtolmax or 0.1 but at least ma57_pivtol). A
/// MumpsMa57Session is open around every solve; an error it recorded is appended to
/// backend_status and makes the solve fail. (MA57's interface raises the pivot tolerance by
/// pivtol^0.75 where Ipopt's MUMPS interface takes pivtol^0.5.)
///
/// Variable scales (VariableSet::scale, any ≠ 1) set `nlp_scaling_method user-scaling`: Ipopt
/// works with x / scale, and the objective and each constraint row get Ipopt's gradient rule
/// (scaled down so that the largest derivative with respect to the scaled variables at the
/// starting point is `nlp_scaling_max_gradient`, floored at `nlp_scaling_min_value`; fixed
/// variables left out, as Ipopt's own rule does). A pass-through `nlp_scaling_method` wins and
/// then drops the scales.
///
/// The iteration callback receives Ipopt's iteration number, objective and the primal and dual
/// infeasibility (intermediate_callback); returning false stops with kUserStop.
class IpoptSolver final : public Solver {
 public:
  /// Throws std::invalid_argument on an option Ipopt rejects (naming it), a warm start whose
  /// sizes differ from the program, HessianMode::kExact for a program without Hessians, or
  /// (through MA57) a mumps_pivtol or mumps_pivtolmax outside (0, 1).
  SolverResult Solve(Program& program, const SolverOptions& options) override;
};

}  // namespace caper::opt
