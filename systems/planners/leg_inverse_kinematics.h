#pragma once

#include <Eigen/Core>

#include "systems/controllers/leg_kinematics.h"

namespace caper {

/// Settings of SolveLegInverseKinematics.
struct LegIkOptions {
  int max_iterations = 20;
  double tolerance = 1e-9;  ///< m: stop once |target − p_f| is below this
};

/// What SolveLegInverseKinematics reached.
struct LegIkResult {
  double error = 0.0;  ///< |target − p_f(q)| at the returned q (m)
  int iterations = 0;  ///< Newton steps taken
  bool converged = false;
};

/// Inverse kinematics of one 3-joint leg, in the spirit of Pinocchio's free functions on a model
/// and a workspace (here `legs`, which holds both): moves the leg coordinates of q (size nq) so
/// that the foot of leg `foot`, relative to its hip in the base frame
/// (LegKinematics::foot_position), reaches `target`. Newton's method from q: each step solves J δ =
/// target − p_f(q) with J the leg's 3 × 3 Jacobian (partial-pivot LU) and clamps every coordinate
/// to the model's position limits; it stops once |error| < tolerance or after max_iterations steps.
/// The other coordinates of q are untouched. On return `legs` holds the kinematics at the returned
/// q. Used by the FullBodyPlanner's Remark 4 extension and the SRB + kinematics baseline
/// (examples/ablation), so both move a leg the same way.
/// Throws std::invalid_argument if `foot` is not a leg of `legs`, the leg does not have exactly
/// 3 joints, or q is not of size nq.
LegIkResult SolveLegInverseKinematics(LegKinematics& legs, int foot, const Eigen::Vector3d& target,
                                      Eigen::VectorXd* q, const LegIkOptions& options = {});

}  // namespace caper
