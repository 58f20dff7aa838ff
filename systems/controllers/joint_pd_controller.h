#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"

namespace caper {

/// Where the joints sit in the plant's `state` = [q; v].
struct JointStateLayout {
  int num_positions = 0;          // nq
  int num_velocities = 0;         // nv
  int num_joints = 0;             // actuated joints
  int joint_position_offset = 0;  // index of the first joint angle in q
  int joint_velocity_offset = 0;  // index of the first joint velocity in v
  /// A floating base with a quaternion: q = [p, quat, joints], v = [v, ω, joints].
  static JointStateLayout FloatingBase(int num_joints) {
    return {7 + num_joints, 6 + num_joints, num_joints, 7, 6};
  }
  int state_size() const { return num_positions + num_velocities; }
};

/// The low-level joint PD of eq. (6), running at 10 kHz in the paper:
///   τ = τ_ff + K_p,joint (q_d − q) + K_d,joint (q̇_d − q̇).
/// The torque is discrete state updated every `period`, held between updates.
///
/// Ports: inputs `tau_ff`, `q_des`, `v_des` (vector, num_joints), `state` (vector, nq + nv);
/// output `tau` (vector, num_joints).
/// Throws: std::invalid_argument if a gain vector's size is not num_joints.
class JointPdController final : public LeafSystem {
 public:
  JointPdController(const JointStateLayout& layout, const Eigen::VectorXd& kp,
                    const Eigen::VectorXd& kd, double period = 1e-4);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  JointStateLayout layout_;
  Eigen::VectorXd kp_, kd_;
};

}  // namespace caper
