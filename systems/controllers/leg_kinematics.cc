#include "systems/controllers/leg_kinematics.h"

#include <stdexcept>

#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"

namespace caper {

using multibody::JointType;

LegKinematics::LegKinematics(const multibody::Model& model,
                             const std::vector<std::string>& foot_frames)
    : model_(model), data_(model_), q_(Eigen::VectorXd::Zero(model.nq)) {
  for (int j = 1; j < model_.njoints; ++j) {
    if (model_.joint_type[j] == JointType::kFree) {
      if (j != 1 || model_.parent[j] != 0) {
        throw std::invalid_argument("LegKinematics: the free joint '" + model_.joint_name[j] +
                                    "' must be the root joint");
      }
      base_nq_ = model_.nq_joint[j];
      base_nv_ = model_.nv_joint[j];
    }
  }
  num_joints_ = model_.nv - base_nv_;
  layout_ = {model_.nq, model_.nv, num_joints_, base_nq_, base_nv_};
  leg_of_joint_.assign(num_joints_, -1);
  frame_jacobian_.setZero(6, model_.nv);
  for (const std::string& name : foot_frames) {
    if (!model_.HasFrame(name)) {
      throw std::invalid_argument("LegKinematics: the model has no foot frame '" + name + "'");
    }
    Leg leg;
    leg.frame_name = name;
    leg.frame = model_.FrameIndex(name);
    const int foot_index = static_cast<int>(legs_.size());
    for (const int j : model_.support[model_.frames[leg.frame].body]) {
      if (model_.joint_type[j] == JointType::kFree) continue;
      if (model_.nv_joint[j] != 1) {
        throw std::invalid_argument("LegKinematics: joint '" + model_.joint_name[j] +
                                    "' on the leg of '" + name + "' has " +
                                    std::to_string(model_.nv_joint[j]) + " coordinates, not 1");
      }
      const int entry = model_.idx_v[j] - base_nv_;
      if (leg_of_joint_[entry] != -1) {
        throw std::invalid_argument(
            "LegKinematics: joint '" + model_.joint_name[j] + "' is on the legs of both '" +
            legs_[leg_of_joint_[entry]].frame_name + "' and '" + name + "'");
      }
      leg_of_joint_[entry] = foot_index;
      if (leg.joints.empty()) leg.hip_joint = j;
      leg.joints.push_back(entry);
      leg.velocities.push_back(model_.idx_v[j]);
    }
    if (leg.joints.empty()) {
      throw std::invalid_argument("LegKinematics: foot frame '" + name +
                                  "' has no joint between it and the base");
    }
    leg.jacobian.setZero(3, static_cast<int>(leg.joints.size()));
    leg.angular_jacobian.setZero(3, static_cast<int>(leg.joints.size()));
    legs_.push_back(std::move(leg));
  }
  // Hips: the first leg joint's origin with the base at the identity (it does not move with the
  // leg's own joints).
  if (base_nq_ > 0) q_[6] = 1.0;  // identity quaternion (x, y, z, w)
  multibody::ForwardKinematics(model_, data_, q_);
  for (Leg& leg : legs_) {
    leg.hip = data_.oMi[leg.hip_joint].translation();
  }
}

void LegKinematics::Update(const Eigen::Ref<const Eigen::VectorXd>& q) {
  q_.tail(model_.nq - base_nq_) = q.tail(model_.nq - base_nq_);
  multibody::ForwardKinematics(model_, data_, q_);
  for (Leg& leg : legs_) {
    multibody::FrameJacobian(model_, data_, leg.frame,
                             multibody::ReferenceFrame::kLocalWorldAligned, frame_jacobian_);
    leg.position = data_.oMf[leg.frame].translation() - leg.hip;
    for (int k = 0; k < static_cast<int>(leg.velocities.size()); ++k) {
      leg.jacobian.col(k) = frame_jacobian_.block<3, 1>(0, leg.velocities[k]);
      leg.angular_jacobian.col(k) = frame_jacobian_.block<3, 1>(3, leg.velocities[k]);
    }
  }
}

Eigen::Vector3d LegKinematics::FootVelocity(int foot,
                                            const Eigen::Ref<const Eigen::VectorXd>& qd_j) const {
  const Leg& leg = legs_[foot];
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < static_cast<int>(leg.joints.size()); ++k) {
    v += leg.jacobian.col(k) * qd_j[leg.joints[k]];
  }
  return v;
}

}  // namespace caper
