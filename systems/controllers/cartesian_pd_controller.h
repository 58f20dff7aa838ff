#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "models/multibody/model.h"
#include "systems/controllers/leg_kinematics.h"

namespace caper {

/// The jumping controller's Cartesian PD (§III), running at 1 kHz in the paper:
///   τ_ff,leg = J(q_j)ᵀ [K_p (p_f,d − p_f) + K_d (v_f,d − v_f)] + τ_d,leg   for every leg,
/// with p_f the foot position relative to its hip in the base frame, v_f = J q̇_leg its velocity
/// (see LegKinematics), J the 3 × (leg joints) leg Jacobian from the multibody model, and K_p,
/// K_d diagonal (per base-frame axis, the same for every leg). Joints on no leg get τ_d alone.
/// The legs, their joints and hips are found from the model's kinematic tree and the foot frame
/// names; nothing here is specific to a robot. The torque is discrete state updated every
/// `period` (zero before the first update), read from the inputs before the tick.
///
/// Ports: inputs `foot_pos_des`, `foot_vel_des` (vector, 3·num_feet, in the order of
/// `foot_frames`), `tau_des` (vector, num_joints), `state` (vector, nq + nv: [q; v] of the model);
/// output `tau_ff` (vector, num_joints).
/// Memory: the update does not allocate (the kinematics workspace is per-context scratch, so
/// one controller may run in several contexts at once).
/// Throws: std::invalid_argument from LegKinematics for feet it cannot resolve, and if a gain
/// is negative or not finite.
class CartesianPdController final : public LeafSystem {
 public:
  CartesianPdController(const multibody::Model& model, const std::vector<std::string>& foot_frames,
                        const Eigen::Vector3d& kp, const Eigen::Vector3d& kd, double period = 1e-3);

  /// The legs (topology and hips; their kinematics workspace is each context's own).
  const LegKinematics& legs() const { return legs_; }

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  LegKinematics legs_;
  int legs_scratch_ = -1;  // a LegKinematics per context, updated each tick
  Eigen::Vector3d kp_, kd_;
};

}  // namespace caper
