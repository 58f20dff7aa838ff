#include "models/a1/a1_parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/common/find_resource.h"

namespace caper::a1 {
namespace {

void CheckActuator(const ActuatorModel& model) {
  if (!(model.gear_ratio > 0.0) || !(model.torque_constant > 0.0) ||
      !(model.winding_resistance > 0.0) || !(model.max_voltage > 0.0) ||
      !(model.max_joint_torque > 0.0)) {
    throw std::invalid_argument("ActuatorModel: every parameter must be positive");
  }
}

}  // namespace

double ActuatorModel::NoLoadSpeed() const {
  CheckActuator(*this);
  return max_voltage / (gear_ratio * torque_constant);
}

TorqueRange ActuatorModel::TorqueRangeAt(double joint_speed) const {
  CheckActuator(*this);
  if (!std::isfinite(joint_speed)) {
    throw std::invalid_argument("ActuatorModel::TorqueRangeAt: joint_speed must be finite");
  }
  const double k = gear_ratio * torque_constant;
  const double gain = k / winding_resistance;  // N·m per volt of headroom
  const double back_emf = k * joint_speed;
  const double upper = std::min(max_joint_torque, (max_voltage - back_emf) * gain);
  const double lower = std::max(-max_joint_torque, (-max_voltage - back_emf) * gain);
  return {lower, upper};
}

double ActuatorModel::TorqueLimit(double joint_speed) const {
  const TorqueRange range = TorqueRangeAt(std::abs(joint_speed));
  return std::clamp(range.upper, 0.0, max_joint_torque);
}

const JointRange& A1Parameters::JointRangeOf(int joint) const {
  switch (joint) {
    case 0:
      return hip_range;
    case 1:
      return thigh_range;
    case 2:
      return calf_range;
    default:
      throw std::invalid_argument("A1Parameters::JointRangeOf: joint must be 0, 1 or 2, got " +
                                  std::to_string(joint));
  }
}

Eigen::Matrix<double, A1Parameters::kNumJoints, 1> A1Parameters::AllLegs(
    const std::array<double, 3>& leg_pose) const {
  Eigen::Matrix<double, kNumJoints, 1> q;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) q(leg * kJointsPerLeg + j) = leg_pose[j];
  }
  return q;
}

std::array<std::string, A1Parameters::kNumJoints> A1Parameters::JointNames() const {
  static constexpr std::array<std::string_view, kJointsPerLeg> kKinds{"hip", "thigh", "calf"};
  std::array<std::string, kNumJoints> names;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      names[leg * kJointsPerLeg + j] =
          std::string(leg_names[leg]) + "_" + std::string(kKinds[j]) + "_joint";
    }
  }
  return names;
}

std::string A1UrdfPath() { return FindResource("robots/a1/a1.urdf"); }

}  // namespace caper::a1
