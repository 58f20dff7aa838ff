#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/data.h"
#include "models/multibody/model.h"
#include "systems/controllers/joint_pd_controller.h"

namespace caper {

/// The legs of a robot, found from its kinematic tree: for each named foot frame, the leg is the
/// chain of 1-dof joints from the base to the foot's body, and its hip is the origin of the
/// leg's first joint. Nothing is specific to a robot: any URDF model whose feet hang from
/// disjoint chains of revolute/prismatic joints works (an A1 leg is hip, thigh, calf).
///
/// Frames and coordinates
/// - The base is the floating body (the model's free joint, which must be joint 1 off the world)
///   or, for a fixed-base model, the world. "Base frame" quantities do not depend on the base
///   pose: Update() evaluates the kinematics with the base at the identity.
/// - Joint vectors (q_j, q̇_j, τ) have one entry per actuated coordinate, in the model's order:
///   joint k of the model owns entry idx_v[k] − nv_base (nv_base = 6 with a free joint, else 0).
/// - p_f(q_j) = foot origin − hip origin, base frame; J = ∂p_f/∂q_leg (3 × leg joints); the foot
///   velocity relative to its hip, seen in the base frame, is v_f = J q̇_leg (the hip is fixed in
///   the base).
///
/// Memory: all workspace is allocated at construction; Update() does not allocate. Not
/// thread-safe (one object per controller, used from its update only).
/// Throws: std::invalid_argument (naming the frame) if a foot frame does not exist, has no joint
/// between it and the base, lies on a chain with a joint of more than one coordinate, or shares a
/// joint with another foot; or if the free joint is not the root joint.
class LegKinematics {
 public:
  LegKinematics(const multibody::Model& model, const std::vector<std::string>& foot_frames);

  const multibody::Model& model() const { return model_; }
  int num_feet() const { return static_cast<int>(legs_.size()); }
  /// Actuated coordinates: the length of q_j, q̇_j and τ.
  int num_joints() const { return num_joints_; }
  /// Where q_j and q̇_j sit in the plant's state [q; v].
  const JointStateLayout& layout() const { return layout_; }
  const std::string& foot_frame(int foot) const { return legs_[foot].frame_name; }
  /// Entries of leg `foot`'s joints in the joint vector, from the hip outwards.
  const std::vector<int>& leg_joints(int foot) const { return legs_[foot].joints; }
  /// The hip (origin of the leg's first joint) in the base frame; constant.
  const Eigen::Vector3d& hip_position(int foot) const { return legs_[foot].hip; }
  /// -1 if joint-vector entry `joint` belongs to no leg, else the leg's index.
  int leg_of_joint(int joint) const { return leg_of_joint_[joint]; }

  /// Evaluates p_f and J for every leg at the configuration q (size nq; the base part is
  /// ignored).
  void Update(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// After Update(): p_f of leg `foot` (foot relative to hip, base frame).
  const Eigen::Vector3d& foot_position(int foot) const { return legs_[foot].position; }
  /// After Update(): J of leg `foot` (3 × leg joints).
  const Eigen::Matrix3Xd& jacobian(int foot) const { return legs_[foot].jacobian; }
  /// After Update(): the foot frame's angular velocity per leg joint rate, base frame (3 × leg
  /// joints): a point on the foot's body at o from the frame's origin moves at (J − [o]× J_ω) q̇.
  const Eigen::Matrix3Xd& angular_jacobian(int foot) const { return legs_[foot].angular_jacobian; }
  /// After Update(): v_f = J q̇_leg, with q̇_j the joint velocities (size num_joints()).
  Eigen::Vector3d FootVelocity(int foot, const Eigen::Ref<const Eigen::VectorXd>& qd_j) const;

 private:
  struct Leg {
    std::string frame_name;
    int frame = 0;
    int hip_joint = 0;            // the model's index of the leg's first joint
    std::vector<int> joints;      // entries in the joint vector
    std::vector<int> velocities;  // columns in the model's v
    Eigen::Vector3d hip = Eigen::Vector3d::Zero();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Matrix3Xd jacobian;
    Eigen::Matrix3Xd angular_jacobian;
  };
  multibody::Model model_;
  int base_nq_ = 0, base_nv_ = 0, num_joints_ = 0;
  JointStateLayout layout_;
  std::vector<Leg> legs_;
  std::vector<int> leg_of_joint_;
  // Workspace.
  multibody::Data data_;
  Eigen::VectorXd q_;
  multibody::Matrix6X<double> frame_jacobian_;
};

}  // namespace caper
