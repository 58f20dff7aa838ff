#pragma once

#include <string>
#include <vector>

#include "framework/core/leaf_system.h"
#include "models/multibody/model.h"
#include "optimization/full_body/joint_plan.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/planners/full_body_planner.h"

namespace caper {

/// Settings of the SRB + kinematics baseline. FromFullBody takes the knot step, the pre-landing
/// segment and Remark 4's landing extension from the full-body planner's options, so that the
/// two planners differ only in how they turn the SRB plan into joint trajectories.
struct SrbKinematicsPlannerOptions {
  /// Knot step (s), as the full-body problem's; 0: the task's full_body.dt. One step for every
  /// phase: a task's phase_dt is not applied, so the baseline's a pre-landing knots span a·dt.
  double dt = 0.0;
  int pre_landing_knots = -1;  ///< a (knots of the landing posture before T); -1: the task's
  /// A stance foot farther than this from its contact point after the leg's inverse kinematics
  /// is out of reach (m).
  double reach_tolerance = 1e-3;
  /// Push-off: in the last lift_off_window of a foot's stance the SRB plan can ask for more leg
  /// than there is (the (2c) spheres reach past the legs' full extension, and the trunk sits
  /// above the whole-body COM). There a foot up to max_lift_off_deficit short of its contact point,
  /// its leg clamped at the joint limits, is taken to leave the ground early (counted in the
  /// SrbKinematicsReport); elsewhere, or farther, it is out of reach.
  double lift_off_window = 0.05;      // s
  double max_lift_off_deficit = 0.1;  // m
  /// Remark 4 (FullBodyPlannerOptions): the same extension of the pre-landing foot references.
  double landing_extension_time = 0.03;  // s
  double max_landing_extension = 0.06;   // m
  std::vector<std::string> foot_frames = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

  static SrbKinematicsPlannerOptions FromFullBody(const FullBodyPlannerOptions& full_body);
};

/// What the SRB + kinematics baseline had to give up on: the stance knots whose foot its leg
/// could not reach during push-off (SrbKinematicsPlannerOptions::lift_off_window).
struct SrbKinematicsReport {
  int early_lift_off_knots = 0;         ///< (knot, foot) pairs taken as an early lift-off
  double max_lift_off_deficit_m = 0.0;  ///< the largest such distance from the contact point
  std::string worst;                    ///< "foot FR at knot 54 (t = 0.540 s)"; "" if none
};

/// The joint plan of the SRB + kinematics baseline (SrbKinematicsPlanner, whose name `block`
/// the errors carry): see the class. Fills `report` if given. Throws as the class does.
opt::JointPlan PlanSrbKinematics(const multibody::Model& model, const opt::JumpTask& task,
                                 const opt::SrbPlan& srb_plan,
                                 const SrbKinematicsPlannerOptions& options = {},
                                 const std::string& block = "srb_kinematics_planner",
                                 SrbKinematicsReport* report = nullptr);

/// The baseline of the paper's Fig. 3 (§IV-B, "SRB + full-body kinematics"): a stand-in for the
/// FullBodyPlanner that turns the SRB plan into joint trajectories by kinematics alone, with no
/// torque variables and no full-body dynamics.
///
/// This is the two-stage form of the idea of the paper's ref. [9] (Chignoli and Kim): the SRB
/// problem (2) with its (2c) foot-workspace constraints is solved first (by the upstream
/// SrbPlanner), then the legs' joint-space kinematics is imposed on its solution. Ref. [9]
/// imposes the joint-space kinematics inside the SRB NLP; the two agree wherever the SRB plan is
/// within the legs' reach. It is not quite everywhere: the (2c) spheres reach past a leg's full
/// extension, so in the last knots of the push-off the SRB plan can ask for more leg than there
/// is (up to 7 cm in the last 40 ms of stance on the small spin hop of the tests; nothing on the
/// paper's 90° spin jump). There the leg is clamped at its limits and the foot leaves the ground
/// early (lift_off_window), which an NLP with the kinematics inside would have planned around;
/// this is counted in the SrbKinematicsReport, and a stance foot out of reach anywhere else is
/// an error. What the baseline lacks in both
/// forms is what Fig. 3 is about: the legs' mass and inertia and the torques that move them. It
/// is an honest baseline here because everything else is the standard pipeline's: the same SRB
/// plan, knot step, pre-landing posture q_N^d and Remark 4 extension, the same controllers and
/// plant; only this block is swapped for the full-body planner.
///
/// The plan, at the full-body knots (N_i = max(1, round(T_i / dt)) per phase; knot m of phase i
/// reads the SRB plan at T_start,i + (m / N_i) T_i, plan step dt, as the full-body problem does):
/// - base: R_k = R_srb(t_k); position p_base,k = p_com(t_k) − R_k c_b(q_j,k), with c_b the
///   whole-body COM in the base frame at the knot's joint angles (so the robot's COM is the
///   SRB's; three fixed-point passes with the stance IK);
/// - stance legs (the SRB plan's contact schedule, by interval; a foot is held at the start knot
///   of each of its stance intervals, where the full-body problem holds it at both ends): the
///   joint angles by the leg's inverse kinematics (multibody::SolveLegInverseKinematics, Newton
///   from the previous knot, clamped to the joint position limits) so that the foot stays at its
///   SRB contact point, the target in the base frame R_kᵀ(p_contact − p_base,k);
/// - flight legs: from their angles at the last stance knot to the landing posture q_N^d (the
///   task's final_joint_angles, else the A1 standing pose) along a smoothstep 3u² − 2u³ that
///   reaches it at the posing time T_posing = (N − a) dt, then held;
/// - velocities: finite differences v_k = (q_k ⊖ q_{k−1}) / dt (the full-body problem's backward
///   Euler convention), v_0 = 0; the joints' must stay within the model's velocity limits;
/// - torques, with no optimization: τ_leg = −J_legᵀ (R_kᵀ f_foot) for a stance foot with the SRB
///   force f_foot (world) of the knot and J_leg the leg's Jacobian in the base frame, zero in
///   flight (leg gravity and inertia neglected: the baseline's weakness);
/// - foot positions and velocities relative to the hips (base frame), the SRB contact forces,
///   and posing_time, as the full-body plan holds them; then Remark 4 (ApplyLandingExtension).
///
/// Ports: input `srb_plan` (abstract opt::SrbPlan); output `joint_plan` (abstract opt::JointPlan;
/// depends on the input and the parameters), as FullBodyPlanner's.
/// Throws: std::runtime_error naming the block, the task, the knot (and its time), the foot and
/// the joints at a limit, when a stance foot is out of reach of its leg within the joint limits
/// (farther than reach_tolerance, outside the push-off allowance above), or naming the joint
/// when it would move faster than its velocity limit; std::invalid_argument naming the block and
/// port when the input plan failed or does not fit the task or the model (phases, feet, pre-landing
/// knots).
class SrbKinematicsPlanner final : public LeafSystem {
 public:
  SrbKinematicsPlanner(const multibody::Model& model, const opt::JumpTask& task,
                       SrbKinematicsPlannerOptions options = {});

  const opt::JumpTask& GetTask(const Context& context) const;

 private:
  void CalcPlan(const Context& context, opt::JointPlan* plan) const;
  multibody::Model model_;
  SrbKinematicsPlannerOptions options_;
};

}  // namespace caper
