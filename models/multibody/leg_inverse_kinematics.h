#pragma once

// Inverse kinematics of one 3-joint leg (a foot frame hanging from the base by three 1-dof joints,
// e.g. an A1 leg: hip, thigh, calf), by Newton's method clamped to the position limits.
//
// The leg of a frame F is every joint on the path from the root to F's body (model.support)
// except a free joint: for a floating-base model the joints between the base and F, for a fixed
// base all of them. The foot position is F's origin in the world at the configuration q, base pose
// included; a caller that works in the base frame passes q with the base at the identity (and the
// target in base coordinates).

#include <Eigen/Core>

#include "models/multibody/data.h"
#include "models/multibody/model.h"

namespace caper::multibody {

/// Settings of SolveLegInverseKinematics.
struct LegIkOptions {
  int max_iterations = 20;
  double tolerance = 1e-9;  ///< m: stop once |target − p_F(q)| is below this
};

/// What SolveLegInverseKinematics reached.
struct LegIkResult {
  double error = 0.0;  ///< |target − p_F(q)| at the returned q (m)
  int iterations = 0;  ///< Newton steps taken
  bool converged = false;
};

/// Moves the leg coordinates of q (size nq) so that the origin of frame `foot_frame` reaches
/// `target` (world). Newton's method from q: each step solves J δ = target − p_F(q), with J the
/// 3 × 3 block of F's kLocalWorldAligned Jacobian (linear rows) at the leg's three velocity
/// columns (partial-pivot LU), and clamps every leg coordinate to the model's position limits; it
/// stops once |error| < tolerance or after max_iterations steps. Every other coordinate of q is
/// untouched. On return `data` holds ForwardKinematics and F's placement at the returned q.
/// Does not allocate (data.J holds the frame Jacobian).
/// Used by the full-body optimization's initial guess, the FullBodyPlanner's Remark 4 extension,
/// the PredictedLandingPosture block and the SRB + kinematics baseline (apps/ablation), so all of
/// them move a leg the same way. Throws std::invalid_argument if `foot_frame` is not a frame of the
/// model, its leg is not exactly 3 joints of one coordinate each, or q is not of size nq.
LegIkResult SolveLegInverseKinematics(const Model& model, Data& data, int foot_frame,
                                      const Eigen::Vector3d& target, Eigen::VectorXd* q,
                                      const LegIkOptions& options = {});

}  // namespace caper::multibody
