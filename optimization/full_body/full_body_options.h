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
  /// The RNEA's base rows at (q_k, v_k, a_k), as the joint rows (these options' default; the
  /// exact Hessian needs it).
  kNewtonEuler,
  /// The centroidal momentum balance over each interval (centroidal_momentum_residual.h): exact
  /// momentum conservation in flight at the knots, so the plant then has the plan's momentum.
  /// What a task gets unless it says full_body.momentum_transcription: false (WithTaskSettings).
  kMomentumBalance,
};

/// Typical magnitudes of the full-body decision variables (VariableSet::SetScale): Ipopt then
/// steps in, and builds its L-BFGS model of, the variables divided by these. Unscaled, a force
/// of ~100 N and a joint angle of ~1 rad look alike to the initial L-BFGS matrix σI, and most
/// iterations go to learning the difference. These need 2-4x fewer Ipopt iterations than all
/// ones on the paper's jumps (benchmarks/RESULTS.md, "Variable scaling").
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
    // AMD ordering (0): cheaper factorizations on these banded KKT systems than the AMF that
    // MUMPS's automatic choice picks, and than METIS, PORD or SCOTCH. The probing mu oracle spends
    // fewer solves per iteration than the quality function limited-memory runs default to. Other
    // L-BFGS histories, SR1 and no NLP scaling did worse (benchmarks/RESULTS.md, "Speed at
    // dt = 10 ms" and "Variable scaling").
    s.int_options["mumps_pivot_order"] = 0;
    s.string_options["mu_oracle"] = "probing";
    // L-BFGS spends its last iterations polishing the dual infeasibility with the objective
    // fixed to 7 digits: stop once it changes by < 1e-7 (relative) over 5 iterations with the
    // constraints still within 5e-7. The same optimum in fewer iterations (benchmarks/RESULTS.md,
    // "Speed at dt = 10 ms").
    s.double_options["acceptable_tol"] = 1e-2;
    s.double_options["acceptable_constr_viol_tol"] = 0.5 * s.constraint_tolerance;
    s.double_options["acceptable_compl_inf_tol"] = 1e-6;
    s.double_options["acceptable_obj_change_tol"] = 1e-7;
    s.int_options["acceptable_iter"] = 5;
    // The blocks on every core (Program::SetEvaluationThreads): the derivatives are independent
    // per block, and two cores take about a third off their wall time (benchmarks/RESULTS.md,
    // "full-body TO").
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
  /// The stance forces act one foot radius below the foot frame (FullBodyKnotData::contact_depth),
  /// where the foot sphere touches the ground and the plant applies them; false: at the frame's
  /// origin, the sphere's centre (benchmarks/RESULTS.md, "Robustness", the contact point).
  bool contact_below_foot = true;
  /// With contact_below_foot: a stance foot sphere rolls on the ground without slipping
  /// (stance_foot_position.h) instead of its centre being held where it touched down.
  bool rolling_feet = true;
  /// With kMomentumBalance: the base position moves with the COM's trapezoid step over the knots'
  /// linear momenta (centroidal_momentum_residual.h) instead of v_{k+1}'s body velocity, which
  /// puts a flight's COM on gravity's parabola exactly (PlanPhysics). Off: the body-velocity step
  /// keeps it within PlanPhysicsBounds already (0.001-0.009 m/s² sideways at 5-10 ms knots), and
  /// with the step on the flips that land lost 20-37 points under `caper robust`
  /// (benchmarks/RESULTS.md, "Robustness", plan physics).
  bool com_step = false;
  /// When the task asks for the momentum transcription (full_body.momentum_transcription),
  /// WithTaskSettings turns on world_frame_step and kMomentumBalance; false keeps these options'
  /// own (an experiment, or exact_hessian, which needs kNewtonEuler).
  bool task_transcription = true;
  /// With kLegInverseKinematics: the stance forces from the reference's SRB forces (when it has
  /// them; in the friction cone and the normal-force bounds) and τ = −J_legᵀ F for the stance
  /// legs, instead of the weight share and τ = 0. Fewer iterations over the paper's jumps in all
  /// than kFinalJoints or the IK joints alone (this off), though not on every jump, and the same
  /// optima (benchmarks/RESULTS.md, "Initial guess from the SRB reference by leg IK").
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

/// The options with the task's full-body settings filled in: dt when options.dt is 0; when the
/// task asks for the momentum transcription and options.task_transcription is on,
/// world_frame_step and kMomentumBalance; without the task's rolling_contact, neither
/// contact_below_foot nor rolling_feet.
inline FullBodyOptions WithTaskSettings(FullBodyOptions options, const FullBodySettings& task) {
  if (options.dt == 0.0) options.dt = task.dt;
  if (!task.rolling_contact) {
    options.contact_below_foot = false;
    options.rolling_feet = false;
  }
  if (task.momentum_transcription && options.task_transcription) {
    options.world_frame_step = true;
    options.base_dynamics = FullBodyBaseDynamics::kMomentumBalance;
  }
  return options;
}

}  // namespace caper::opt
