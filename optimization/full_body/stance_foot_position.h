#pragma once

// A stance foot held in place at position level: the world position of the foot frame's origin
// (the centre of the foot sphere), bounded above and below by the same point (the contact point
// plus the sphere radius along the terrain normal). Inputs: x_k (18). Output: 3 (m).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/kinematics.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

struct StanceFootPosition {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = 3;
  static constexpr auto kHessianInputs = kFbRotationAndJointInputs;
  static constexpr auto kLinearInputs = kFbPositionInputs;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;        // k of each row block
  std::vector<int> foot_frames;  // the foot of each row block

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    multibody::ForwardKinematics(model, work, q);
    y = multibody::FramePosition(model, work, foot_frames[j]);
  }
};

}  // namespace caper::opt
