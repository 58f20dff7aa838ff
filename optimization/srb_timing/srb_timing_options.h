#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "models/srb/srb_model.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/nlp/solver.h"
#include "optimization/nlp/solver_options.h"

namespace caper::opt {

/// Which angular velocity advances R over an interval in (2f); see RotationStep.
enum class SrbRotationUpdate {
  kMagnus,    // R_k Exp(dt (Ω_k + Ω_{k+1})/2 + dt²/12 Ω_k × Ω_{k+1}): 4th order (default)
  kMidpoint,  // R_{k+1} = R_k Exp(dt (Ω_k + Ω_{k+1}) / 2): second order
  kPaper,     // R_{k+1} = R_k Exp(dt Ω_k), as printed in (2f): first order
};

/// Settings of SolveSrbTiming beyond the task itself.
struct SrbTimingOptions {
  /// Ipopt settings; DefaultSrbSolverOptions() unless replaced.
  SolverOptions solver;
  /// The NLP back end; null: IpoptSolver. Another back end (NloptSolver) needs `solver` without
  /// Ipopt's pass-through option names (DefaultSrbSolverOptions has some), or it throws.
  std::shared_ptr<Solver> backend;
  /// kExact: Hessians of every block (nested AutoDiff, hand-written for the wrench sums);
  /// kLimitedMemory: Ipopt's L-BFGS.
  HessianMode hessian = HessianMode::kExact;
  /// N_i ← max(1, round(knot_scale · N_i)), for reduced problems in tests.
  double knot_scale = 1.0;
  /// The single rigid body (mass, inertia, gravity); default the A1 (a1::MakeA1SrbModel()).
  srb::SrbModel<double> model;
  /// (2c) workspaces, one per foot of the task. Empty: the task's, or if it has none, the A1's
  /// defaults (DefaultA1FootWorkspaces) when the task's feet are the A1's.
  std::vector<FootWorkspace> foot_workspaces;
  /// Radius of the foot sphere (m): a stance foot's centre is at terrain height + this.
  double foot_radius = 0.02;
  SrbRotationUpdate rotation_update = SrbRotationUpdate::kMagnus;
  /// Overrides JumpTask::taylor_exponential when set.
  std::optional<bool> taylor_exponential;
  /// The force term of the cost as ε_f Σ |f|² T_i/N_i (a per-second integral, see
  /// IntervalForceCost) instead of eq. (2)'s per-knot ε_f Σ |f|².
  bool force_cost_per_second = true;
  /// Rate of the resampled reference (Hz).
  double sample_rate_hz = 100.0;

  SrbTimingOptions();
};

/// tol 1e-6, constr_viol_tol 1e-8 (so that (2f)'s rows keep RᵀR = I to 1e-6 over all knots),
/// acceptable_tol 1e-4 after 10 acceptable iterations, mu_strategy adaptive, linear_solver mumps,
/// max_iter 3000.
SolverOptions DefaultSrbSolverOptions();

/// Workspace spheres (2c) of the A1's feet FR, FL, RR, RL, in the body frame relative to the COM.
///
/// Centres: below each thigh joint (hip x = ±0.1805 m, y = ±(0.047 + 0.0838) m from the URDF) by
/// 0.20 m, the middle of the foot's reach. The thigh-joint-to-foot distance is
/// 2·0.2·|cos(q_calf/2)|, in [0.088, 0.359] m over the calf range [-2.697, -0.916] rad; a radius of
/// 0.11 m keeps it in [0.09, 0.31] m, inside that range with margin, and reaches sideways less than
/// the hip's ±0.80 rad allows at that depth. Standing (feet 0.27 m below the trunk) and the crouch
/// (0.15 m below) are both inside. The whole-body COM sits ~1 cm from the trunk origin; neglected.
std::vector<FootWorkspace> DefaultA1FootWorkspaces();

}  // namespace caper::opt
