#pragma once

// The whole-body centre of mass c(q_k) (world, m) of knot coordinates x_k (18 inputs, 3 outputs):
// the initial configuration's COM is held at the reference's.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/center_of_mass.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

struct ComPosition {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = 3;
  static constexpr auto kHessianInputs = kFbRotationAndJointInputs;
  static constexpr auto kLinearInputs = kFbPositionInputs;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    y = multibody::CenterOfMass(model, FullBodyWorkspace<T>(model), q);
  }
};

}  // namespace caper::opt
