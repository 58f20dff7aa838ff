#include "systems/planners/leg_inverse_kinematics.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/LU>

namespace caper {

LegIkResult SolveLegInverseKinematics(LegKinematics& legs, int foot, const Eigen::Vector3d& target,
                                      Eigen::VectorXd* q, const LegIkOptions& options) {
  const multibody::Model& model = legs.model();
  if (foot < 0 || foot >= legs.num_feet()) {
    throw std::invalid_argument("SolveLegInverseKinematics: foot " + std::to_string(foot) +
                                " is not one of the " + std::to_string(legs.num_feet()) + " legs");
  }
  if (legs.leg_joints(foot).size() != 3) {
    throw std::invalid_argument("SolveLegInverseKinematics: the leg of '" + legs.foot_frame(foot) +
                                "' has " + std::to_string(legs.leg_joints(foot).size()) +
                                " joints, not 3");
  }
  if (q == nullptr || q->size() != model.nq) {
    throw std::invalid_argument("SolveLegInverseKinematics: q must have size nq = " +
                                std::to_string(model.nq));
  }
  const int joint_offset = legs.layout().joint_position_offset;
  const std::vector<int>& joints = legs.leg_joints(foot);
  LegIkResult result;
  for (; result.iterations < options.max_iterations; ++result.iterations) {
    legs.Update(*q);
    const Eigen::Vector3d error = target - legs.foot_position(foot);
    if (error.norm() < options.tolerance) break;
    const Eigen::Vector3d step = legs.jacobian(foot).leftCols<3>().partialPivLu().solve(error);
    for (int j = 0; j < 3; ++j) {
      const int iq = joint_offset + joints[j];
      (*q)[iq] = std::clamp((*q)[iq] + step[j], model.lower_position_limit[iq],
                            model.upper_position_limit[iq]);
    }
  }
  legs.Update(*q);
  result.error = (target - legs.foot_position(foot)).norm();
  result.converged = result.error < options.tolerance;
  return result;
}

}  // namespace caper
