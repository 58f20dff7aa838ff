#pragma once

// The kinematic tree of a robot, in the spirit of Pinocchio's Model: built once (from a URDF with
// ModelFromUrdfFile / ModelFromUrdfString in urdf_parser.h), then only read. The per-call numbers
// live in a separate DataTpl<T> workspace (data.h).
//
// Conventions
// - Bodies and joints share indices: body i (i = 1..njoints-1) hangs from joint i off body
//   parent[i] < i; index 0 is the world ("universe"). Bodies are ordered depth-first from the root,
//   children in the order their joints appear in the URDF.
// - URDF links joined by fixed joints are merged into one body (their inertias summed in the body
//   frame); each link is still a frame (frames), with its placement in its body.
// - joint_placement[i] is the placement of joint i's frame (= body i's frame at q = 0) in body
//   parent[i]'s frame; the joint moves body i relative to it: about/along joint_axis[i] (unit, in
//   the joint frame) for revolute/continuous/prismatic, freely for kFree.
// - Coordinates: joint i owns q[idx_q[i] .. +nq_joint[i]) and v[idx_v[i] .. +nv_joint[i]).
//   A free joint has q = [p (3, in the parent frame); quaternion (x, y, z, w)] and
//   v = [linear velocity; angular velocity], both in the body frame (Pinocchio's free-flyer).
//   1-dof joints have one angle (rad) or displacement (m) and its rate.
// - Units SI. Gravity is a world vector (default (0, 0, -9.81)).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/se3.h"
#include "models/multibody/spatial_inertia.h"

namespace caper::multibody {

enum class JointType { kFixedToWorld, kFree, kRevolute, kContinuous, kPrismatic };

/// A named frame attached to a body: one per URDF link.
struct Frame {
  std::string name;
  int body = 0;   ///< the body the frame is rigidly attached to (0 = world)
  SE3 placement;  ///< the frame's placement in the body frame
};

enum class GeometryType { kSphere, kBox };

/// A collision shape from a URDF <collision> (spheres and boxes; other shapes are not kept).
struct CollisionGeometry {
  std::string link;  ///< the URDF link it belongs to
  std::string name;  ///< the <collision name=...> attribute, may be empty
  int body = 0;      ///< the body it is attached to
  SE3 placement;     ///< the shape's centre and axes in the body frame
  GeometryType type = GeometryType::kSphere;
  double radius = 0;              ///< sphere radius (m)
  Eigen::Vector3d size{0, 0, 0};  ///< box edge lengths (m)
};

class Model {
 public:
  /// Number of joints including the universe (index 0); equals the number of bodies.
  int njoints = 1;
  int nq = 0;
  int nv = 0;
  bool floating_base = false;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};

  // Per joint/body (index 0 = universe).
  std::vector<int> parent{-1};
  std::vector<JointType> joint_type{JointType::kFixedToWorld};
  std::vector<std::string> joint_name{"universe"};
  std::vector<std::string> body_name{"universe"};
  std::vector<Eigen::Vector3d> joint_axis{Eigen::Vector3d::Zero()};
  /// 0, 1, 2 when joint_axis is exactly +x, +y, +z (a cheaper joint rotation), else -1.
  std::vector<int> principal_axis{-1};
  std::vector<SE3> joint_placement{SE3::Identity()};
  std::vector<SpatialInertia> inertia{SpatialInertia::Zero()};
  std::vector<int> idx_q{0}, idx_v{0}, nq_joint{0}, nv_joint{0};
  /// The bodies whose joints move body i: the path from the root to i (inclusive), root first.
  std::vector<std::vector<int>> support{{}};

  // Per velocity coordinate (size nv; the free joint's six entries are 0 / infinity).
  Eigen::VectorXd damping, friction, velocity_limit, effort_limit;
  // Per configuration coordinate (size nq; -inf/+inf where unlimited, e.g. continuous joints).
  Eigen::VectorXd lower_position_limit, upper_position_limit;

  std::vector<Frame> frames;
  std::vector<CollisionGeometry> collisions;

  /// Names of the joints that have coordinates in q order, the free joint excluded.
  std::vector<std::string> ActuatedJointNames() const;
  /// The index of the frame named `name`; throws std::invalid_argument if there is none.
  int FrameIndex(const std::string& name) const;
  bool HasFrame(const std::string& name) const;
  /// The index of the joint named `name`; throws std::invalid_argument if there is none.
  int JointIndex(const std::string& name) const;
  /// Sum of the masses of all bodies (the world excluded).
  double TotalMass() const;
};

}  // namespace caper::multibody
