#pragma once

#include "framework/core/leaf_system.h"
#include "optimization/full_body/joint_plan.h"

namespace caper {

/// Turns the full-body plan (knots every plan.dt, 10 ms for most tasks) into references at the
/// controller's rate by linear interpolation between knots, as the paper does (§III: "linearly
/// interpolated to get new reference profiles at 1 kHz"). The references are discrete state sampled
/// every `period`, so they change at exactly that rate. After the plan's last knot the final joint
/// configuration is held with zero velocity and zero torque, and the feet at their last positions
/// with zero velocity.
///
/// Ports: input `joint_plan` (abstract opt::JointPlan); outputs `q_des`, `v_des`, `tau_des`
/// (vector, num_joints), `foot_pos_des`, `foot_vel_des` (vector, 3·num_feet: each foot relative to
/// its hip, base frame), `posing_time` (vector, 1: the plan's T_posing; depends on the plan only).
/// Throws: std::invalid_argument at the first update if the plan's sizes do not match the
/// block's, naming the block and the sizes.
class TrajectoryInterpolator final : public LeafSystem {
 public:
  TrajectoryInterpolator(int num_joints, int num_feet, double period = 1e-3);

 private:
  void Sample(const Context& context, DiscreteValues* next) const;
  void CalcSlice(const Context& context, int offset, int size, Eigen::VectorXd* out) const;
  int num_joints_;
  int num_feet_;
};

}  // namespace caper
