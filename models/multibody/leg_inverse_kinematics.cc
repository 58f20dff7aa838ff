#include "models/multibody/leg_inverse_kinematics.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"

namespace caper::multibody {

LegIkResult SolveLegInverseKinematics(const Model& model, Data& data, int foot_frame,
                                      const Eigen::Vector3d& target, Eigen::VectorXd* q,
                                      const LegIkOptions& options) {
  if (foot_frame < 0 || foot_frame >= static_cast<int>(model.frames.size())) {
    throw std::invalid_argument("SolveLegInverseKinematics: frame " + std::to_string(foot_frame) +
                                " is not one of the model's " +
                                std::to_string(model.frames.size()) + " frames");
  }
  const Frame& frame = model.frames[foot_frame];
  std::array<int, 3> iq{}, iv{};
  int num_joints = 0;
  for (const int j : model.support[frame.body]) {
    if (model.joint_type[j] == JointType::kFree) continue;
    if (model.nv_joint[j] != 1 || model.nq_joint[j] != 1) {
      throw std::invalid_argument("SolveLegInverseKinematics: joint '" + model.joint_name[j] +
                                  "' on the leg of '" + frame.name + "' has " +
                                  std::to_string(model.nv_joint[j]) + " coordinates, not 1");
    }
    if (num_joints < 3) {
      iq[num_joints] = model.idx_q[j];
      iv[num_joints] = model.idx_v[j];
    }
    ++num_joints;
  }
  if (num_joints != 3) {
    throw std::invalid_argument("SolveLegInverseKinematics: the leg of '" + frame.name + "' has " +
                                std::to_string(num_joints) + " joints, not 3");
  }
  if (q == nullptr || q->size() != model.nq) {
    throw std::invalid_argument("SolveLegInverseKinematics: q must have size nq = " +
                                std::to_string(model.nq));
  }
  Matrix6X<double>& jacobian = data.J;
  const auto foot_position = [&]() -> Eigen::Vector3d {
    ForwardKinematics(model, data, *q);
    return UpdateFramePlacement(model, data, foot_frame).translation();
  };
  LegIkResult result;
  for (; result.iterations < options.max_iterations; ++result.iterations) {
    const Eigen::Vector3d error = target - foot_position();
    if (error.norm() < options.tolerance) break;
    FrameJacobian(model, data, foot_frame, ReferenceFrame::kLocalWorldAligned, jacobian);
    Eigen::Matrix3d leg_jacobian;
    for (int c = 0; c < 3; ++c) leg_jacobian.col(c) = jacobian.block<3, 1>(0, iv[c]);
    const Eigen::Vector3d step = leg_jacobian.partialPivLu().solve(error);
    if (!step.allFinite()) break;  // a singular leg (straight knee): stop where it is
    for (int c = 0; c < 3; ++c) {
      (*q)[iq[c]] = std::clamp((*q)[iq[c]] + step[c], model.lower_position_limit[iq[c]],
                               model.upper_position_limit[iq[c]]);
    }
  }
  result.error = (target - foot_position()).norm();
  result.converged = result.error < options.tolerance;
  return result;
}

}  // namespace caper::multibody
