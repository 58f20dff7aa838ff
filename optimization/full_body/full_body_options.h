#pragma once

#include "optimization/jump_task/jump_task.h"
#include "optimization/nlp/solver_options.h"

namespace caper::opt {

/// How FullBodyTranscription builds Ipopt's starting point from the reference (both use only the
/// reference: the paper's initial guess from the SRB solution).
enum class FullBodyInitialGuess {
  /// The base on the SRB pose with every joint at q_N^d at every knot, base velocities from the
  /// reference's differences, joint velocities and torques 0, the stance forces sharing the
  /// weight (vertical).
  kFinalJoints,
  /// The base on the SRB pose (COM on p_ref with the knot's joints), each stance leg by inverse
  /// kinematics on its contact point, each flight leg from its last stance angles to q_N^d along a
  /// smoothstep reaching it just before the pre-landing knots; velocities by finite differences
  /// of those knots (base included); the stance forces from the reference's SRB forces and
  /// τ = −J_legᵀ F (FullBodyOptions::initial_forces_from_reference; off: forces and τ as
  /// kFinalJoints; on with a reference without forces: the weight share, with τ = −J_legᵀ F).
  kLegInverseKinematics,
};

/// The six base rows of the dynamics (4) in the transcription.
enum class FullBodyBaseDynamics {
  /// The RNEA's base rows at (q_k, v_k, a_k), as the joint rows (the default).
  kNewtonEuler,
  /// The centroidal momentum balance over each interval (centroidal_momentum_residual.h): exact
  /// momentum conservation in flight at the knots. Measured with world_frame_step on all eight
  /// jumps (benchmarks/RESULTS.md, "The double barrel roll's sideways impulse"): the plans'
  /// momentum is what the plant then has (double barrel roll at lift-off: sideways 2 % off instead
  /// of 50 %), but fewer jumps land (5 of 8 against 6), the double backflip does not converge in
  /// 1000 iterations, and the derivatives cost ~3x (lateral_jump: 32 against 11 ms per
  /// iteration). Not the default.
  kMomentumBalance,
};

/// Typical magnitudes of the full-body decision variables (VariableSet::SetScale): Ipopt then
/// steps in, and builds its L-BFGS model of, the variables divided by these. Unscaled, a force
/// of ~100 N and a joint angle of ~1 rad look alike to the initial L-BFGS matrix σI, and most
/// iterations go to learning the difference. Measured (RESULTS.md, "Variable scaling"): all ones
/// against these, Ipopt iterations lateral_jump 154 -> 52, forward_jump 290 -> 80,
/// spin_jump_90 345 -> 155, barrel_roll 513 -> 130.
struct FullBodyVariableScales {
  double configuration = 1.0;  // rad, m
  double velocity = 10.0;      // rad/s, m/s
  double torque = 10.0;        // N·m
  double force = 100.0;        // N
};

/// Options of the full-body optimization (problem (5)); the weights, a, q_N^d and F_min come from
/// the task's FullBodySettings.
struct FullBodyOptions {
  /// Knot spacing (s); N_i = round(T_i / dt), at least 1. 0: the task's full_body.dt.
  double dt = 0.0;
  /// Exact Hessians of the Lagrangian (every block gives its second derivatives; Ipopt's
  /// hessian_approximation exact) instead of L-BFGS. SolveFullBody sets solver.hessian from it.
  bool exact_hessian = false;
  /// Ipopt: limited-memory Hessian unless exact_hessian.
  SolverOptions solver = [] {
    SolverOptions s;
    s.tolerance = 1e-6;
    s.constraint_tolerance = 1e-6;
    s.max_iterations = 1000;
    s.hessian = HessianMode::kLimitedMemory;
    // No bound relaxation: Ipopt's default (1e-8 relative) lets joint speeds sit just past their
    // limits, and projecting them back at the end broke (4) by 1e-6 N·m (measured).
    s.double_options["bound_relax_factor"] = 0.0;
    // Measured on lateral_jump (51 knots, CPU s; RESULTS.md): MUMPS's automatic ordering picks
    // AMF here, AMD (0) makes the factorizations cheaper (15.9 -> 12.8 s, 162 -> 171 iterations),
    // and the probing mu oracle spends fewer solves per iteration than the quality function that
    // limited-memory runs default to (12.8 -> 11.1-11.7 s, 159 iterations). Tried and not kept:
    // L-BFGS history 3 (232 it.) or 12 (restoration failed), SR1 (604 it.), no NLP scaling
    // (196 it.), single-threaded OpenBLAS (no change).
    s.int_options["mumps_pivot_order"] = 0;
    s.string_options["mu_oracle"] = "probing";
    // L-BFGS polishes the dual infeasibility for the last ~70 of 159 iterations with the
    // objective fixed to 7 digits: stop once it changes by < 1e-7 (relative) over 5 iterations
    // with the constraints still within 5e-7 (lateral_jump: 159 -> 113 it., 11.1 -> 7.8 s CPU,
    // objective 9.052982 both, violation 9e-8).
    s.double_options["acceptable_tol"] = 1e-2;
    s.double_options["acceptable_constr_viol_tol"] = 0.5 * s.constraint_tolerance;
    s.double_options["acceptable_compl_inf_tol"] = 1e-6;
    s.double_options["acceptable_obj_change_tol"] = 1e-7;
    s.int_options["acceptable_iter"] = 5;
    // The blocks on every core (Program::SetEvaluationThreads): barrel roll on the 2-core AMD
    // EPYC VM, interleaved, 1.7-1.8 -> 1.1-1.2 s of derivatives and 7.6-8.0 -> 7.2 s of solve.
    s.evaluation_threads = 0;
    return s;
  }();
  FullBodyVariableScales variable_scales;
  FullBodyInitialGuess initial_guess = FullBodyInitialGuess::kLegInverseKinematics;
  FullBodyBaseDynamics base_dynamics = FullBodyBaseDynamics::kNewtonEuler;
  /// The knot step of knot_step.h: false, the SE(3) exponential of the body twist with
  /// a = (v_{k+1} − v_k)/dt; true, SO(3) × R³ with the base's linear velocity differenced in the
  /// world frame (exact for a spinning body in free fall; measured together with
  /// kMomentumBalance, see there).
  bool world_frame_step = false;
  /// When the task asks for the momentum transcription (full_body.momentum_transcription),
  /// WithTaskSettings turns on world_frame_step and kMomentumBalance; false keeps these options'
  /// own (an experiment, or exact_hessian, which needs kNewtonEuler).
  bool task_transcription = true;
  /// With kLegInverseKinematics: the stance forces from the reference's SRB forces (when it has
  /// them; in the friction pyramid and the normal-force bounds) and τ = −J_legᵀ F for the stance
  /// legs, instead of the weight share and τ = 0. Measured (Ipopt iterations, CPU s on the loaded
  /// 2-core machine) against kFinalJoints: lateral_jump 172 -> 154 (11.4 -> 10.3 s), forward_jump
  /// 244 -> 290 (25.9 -> 30.9 s), spin_jump_90 477 -> 345 (76.6 -> 55.5 s), objectives within
  /// 0.05 %; with the IK joints only (this off): 198, 218, 477 (15.1, 25.2, 79.3 s).
  bool initial_forces_from_reference = true;
  bool voltage_envelope = false;        // the actuator's voltage band (a1::ActuatorModel)
  bool clearance = true;                // link clearance from the terrain
  bool self_collision = true;           // legs with each other and feet with the trunk
  double clearance_margin = 0.01;       // m above the terrain
  double self_collision_margin = 0.01;  // m between shapes
  int pre_landing_knots = -1;           // a; -1: the task's
  /// The final configuration's base (the paper's q_N = q_N^d, with q_N^d's base part the SRB
  /// touchdown pose): |c_N − p_ref,N|_∞ and |δ_N|_∞ within these; negative: off.
  double final_com_tolerance = 0.02;       // m
  double final_rotation_tolerance = 0.05;  // rad
};

/// The options with the task's full-body settings filled in: dt when options.dt is 0, and, when
/// the task asks for the momentum transcription and options.task_transcription is on,
/// world_frame_step and kMomentumBalance.
inline FullBodyOptions WithTaskSettings(FullBodyOptions options, const FullBodySettings& task) {
  if (options.dt == 0.0) options.dt = task.dt;
  if (task.momentum_transcription && options.task_transcription) {
    options.world_frame_step = true;
    options.base_dynamics = FullBodyBaseDynamics::kMomentumBalance;
  }
  return options;
}

}  // namespace caper::opt
