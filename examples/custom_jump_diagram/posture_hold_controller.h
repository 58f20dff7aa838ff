#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "systems/controllers/joint_pd_controller.h"

namespace caper::examples {

/// A user's own landing controller: no force distribution, every joint PD-held at the landing
/// posture, τ = K_p (q_des − q) − K_d q̇, at 1 kHz. It offers the landing controller's ports, so
/// it drops into the Fig. 2 pipeline in place of the QP with one line (custom_jump_diagram.cc).
///
/// Ports: inputs `state` (vector, nq + nv), `contact` (vector, num_feet; unused: the posture is
/// held whatever touches), `q_des` (vector, num_joints); output `tau` (vector, num_joints).
class PostureHoldController final : public LeafSystem {
 public:
  PostureHoldController(const JointStateLayout& layout, int num_feet, double kp, double kd,
                        double period = 1e-3);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  JointStateLayout layout_;
  double kp_, kd_;
};

}  // namespace caper::examples
