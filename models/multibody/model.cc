#include "models/multibody/model.h"

#include <stdexcept>

namespace caper::multibody {

std::vector<std::string> Model::ActuatedJointNames() const {
  std::vector<std::string> names;
  for (int i = 1; i < njoints; ++i) {
    if (joint_type[i] != JointType::kFree && nq_joint[i] > 0) names.push_back(joint_name[i]);
  }
  return names;
}

int Model::FrameIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    if (frames[i].name == name) return i;
  }
  throw std::invalid_argument("Model::FrameIndex: no frame named '" + name + "'");
}

bool Model::HasFrame(const std::string& name) const {
  for (const Frame& frame : frames) {
    if (frame.name == name) return true;
  }
  return false;
}

int Model::JointIndex(const std::string& name) const {
  for (int i = 0; i < njoints; ++i) {
    if (joint_name[i] == name) return i;
  }
  throw std::invalid_argument("Model::JointIndex: no joint named '" + name + "'");
}

double Model::TotalMass() const {
  double mass = 0;
  for (int i = 1; i < njoints; ++i) mass += inertia[i].mass();
  return mass;
}

}  // namespace caper::multibody
