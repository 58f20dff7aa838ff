#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimization/full_body/full_body_solve_report.h"

namespace caper::opt {

/// The full-body plan the jumping controller tracks: knots at a fixed step `dt` from t = 0,
/// holding the configuration q (base position, base quaternion (x, y, z, w), joint angles), the
/// velocity v (base linear and angular velocity in the base frame, joint velocities), the
/// feed-forward joint torques τ_d, and per foot its position and velocity relative to its hip in
/// the base frame (the Cartesian PD's references). Columns are knots.
struct JointPlan {
  std::string task;
  double dt = 0.01;
  std::vector<std::string> feet;    // the order of the foot blocks below (e.g. FR, FL, RR, RL)
  Eigen::MatrixXd q;                // nq × K
  Eigen::MatrixXd v;                // nv × K
  Eigen::MatrixXd joint_torques;    // nj × K
  Eigen::MatrixXd foot_positions;   // 3·nfeet × K
  Eigen::MatrixXd foot_velocities;  // 3·nfeet × K
  Eigen::MatrixXd contact_forces;   // 3·nfeet × K, world frame (zero in flight)
  /// T_posing: the time the pre-landing configuration starts (joint velocity references are zero
  /// from then on); the contact detector switches to landing only after it.
  double posing_time = 0.0;
  FullBodySolveReport report;

  /// Whether the plan may be tracked (report.failure is empty).
  bool ok() const { return report.failure.empty(); }
  int num_knots() const { return static_cast<int>(q.cols()); }
  int num_joints() const { return static_cast<int>(joint_torques.rows()); }
  int num_feet() const { return static_cast<int>(feet.size()); }
  double duration() const { return num_knots() > 1 ? dt * (num_knots() - 1) : 0.0; }
  /// The last knot's joint angles (the landing posture q_N^d).
  Eigen::VectorXd final_joint_angles() const { return q.col(num_knots() - 1).tail(num_joints()); }
};

}  // namespace caper::opt
