#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "models/multibody/model.h"
#include "optimization/full_body/joint_plan.h"
#include "systems/controllers/leg_kinematics.h"

namespace caper {

/// Settings of PredictedLandingPosture.
struct PredictedLandingPostureParameters {
  /// k_v (s): the feet land shifted by k_v times the predicted touchdown velocity's horizontal
  /// deviation from the plan's, towards where the body is going (a capture-point step: the
  /// linear inverted pendulum's sqrt(h/g) is 0.17 s at the A1's 0.27 m).
  double velocity_gain = 0.1;
  /// The largest horizontal shift of a foot from the plan's touchdown position (m).
  double max_foot_shift = 0.1;
  /// The correction is blended in over this time after T_posing (s), so that the joint PD sees
  /// no step.
  double ramp_time = 0.08;
  /// The most Newton steps of each leg's inverse kinematics (multibody::SolveLegInverseKinematics,
  /// from the plan's posture).
  int ik_iterations = 20;
  /// Place the feet level with the surface for the predicted touchdown attitude (else only the
  /// capture shift is applied to the plan's feet, in the body frame).
  bool level_feet = true;
};

/// The landing posture from the predicted touchdown (Remark 4 of the paper generalized): the plan
/// holds the legs in its landing configuration q_N from T_posing on; this block moves each foot to
/// where it should be given the measured flight instead of the planned one.
///
/// At the first tick from T_posing with no foot in contact, from the sensed state:
/// - the whole-body COM c and its velocity ċ (centroidal momentum / mass), world;
/// - the time to touchdown τ: the COM falls ballistically, c_z + ċ_z τ − g τ²/2 = c_N,z (the
///   plan's touchdown COM height; the surface is taken where the plan has it);
/// - the touchdown prediction c_td = c + ċ τ + g τ²/2, ċ_td = ċ + g τ, and the base rotation
///   R_td = Exp(ω τ) R (ω world, constant: the legs are still in this phase);
/// - each foot's world target: the plan's touchdown foot relative to the plan's COM, d_i (world,
///   turned by the predicted heading error), plus the capture shift
///   s = clamp(k_v (ċ_td − ċ_N)_xy, max_foot_shift):   f_i = c_td + Rz(Δψ) d_i + s;
/// - the foot relative to its hip in the predicted base frame,
///   r_i = R_tdᵀ (f_i − p_td) − hip_i with p_td = c_td + R_td Rᵀ (p − c), and the leg's joint
///   angles for r_i by the leg IK (Newton steps from q_N within the joint limits).
/// So a body that is tilted, turned, fast or late at touchdown meets the ground with its feet
/// where the plan meant them relative to the COM and level with the surface; a flight that follows
/// the plan leaves the plan's posture unchanged. The correction (joint angles and foot positions)
/// is computed once and blended in over ramp_time, and the blend is frozen at the first touchdown
/// after T_posing. Once: the flight is ballistic from T_posing, so later ticks would add only the
/// attitude the legs' own swing turns (the trunk's roll inertia is small beside the legs'), and
/// chasing it rolled the body ±20° (benchmarks/RESULTS.md, "Robustness").
///
/// Ports: inputs `joint_plan` (abstract opt::JointPlan), `state` (vector, nq + nv: the sensed
/// [q; v]), `contact` (vector, num_feet: the ContactDetector's), `q_des` (vector, num_joints) and
/// `foot_pos_des` (vector, 3·num_feet: the interpolator's references); outputs `q_des` and
/// `foot_pos_des`: the inputs plus the correction (discrete state, updated every `period`; zero
/// before T_posing).
/// Memory: the update does not allocate (per-context scratch).
/// Throws: std::invalid_argument from LegKinematics for feet it cannot resolve, if a leg does not
/// have exactly 3 joints, if the model has no floating base, or if a parameter is out of range
/// (naming it); at the first update, if the plan's sizes do not match the model's.
class PredictedLandingPosture final : public LeafSystem {
 public:
  PredictedLandingPosture(const multibody::Model& model,
                          const std::vector<std::string>& foot_frames,
                          const PredictedLandingPostureParameters& parameters = {},
                          double period = 1e-3);

  const PredictedLandingPostureParameters& parameters() const { return parameters_; }

 private:
  struct Workspace;
  void Update(const Context& context, DiscreteValues* next) const;

  PredictedLandingPostureParameters parameters_;
  LegKinematics legs_;
  double mass_ = 0.0;
  std::vector<int> foot_frames_;  // the model's frame index of each foot
  int workspace_ = -1;
};

}  // namespace caper
