#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "systems/controllers/joint_pd_controller.h"

namespace caper {

/// The "no landing controller" baseline: a plain joint PD holding the landing posture,
///   τ = K_p (q_des − q) − K_d q̇   (every joint, no force distribution, no trunk feedback),
/// with q_des the interpolator's, which after the plan's end is its final posture q_N^d. It has
/// the LandingQpController's ports, so it replaces it in the Fig. 2 pipeline with one line.
/// The torque is discrete state updated every `period` (zero before the first update).
///
/// Ports: inputs `state` (vector, nq + nv), `contact` (vector, num_feet; unused), `q_des`
/// (vector, num_joints); output `tau` (vector, num_joints).
/// Throws: std::invalid_argument if num_feet < 0, a gain is negative or period ≤ 0.
class PosturePdController final : public LeafSystem {
 public:
  PosturePdController(const JointStateLayout& layout, int num_feet, double kp, double kd,
                      double period = 1e-3);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  JointStateLayout layout_;
  double kp_, kd_;
};

}  // namespace caper
