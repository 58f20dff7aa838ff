#pragma once

// A stance foot held in place at position level: the world position of the foot frame's origin
// (the centre of the foot sphere), bounded above and below by the same point (the contact point
// plus the sphere radius along the terrain normal). Inputs: x_k (18). Output: 3 (m).
//
// Its Jacobian is analytic (FirstOrderKnotSet takes it instead of AutoDiff): with the model's
// tangent at q = (p, R_ref Exp(δ), q_j) (base velocity and rate in the base frame), the foot's
// world velocity is J_lin ν for the linear rows J_lin of its LOCAL_WORLD_ALIGNED frame Jacobian,
// and x's coordinates move that tangent by blockdiag(Rᵀ, J_r(δ), I): ∂p/∂x = J_lin ·
// blockdiag(Rᵀ, J_r(δ), I) (KnotCoordinateDerivative). Forward-mode AutoDiff through the
// whole model's kinematics (18 directions) took 7.4 ms of a 19 ms Jacobian evaluation on the
// barrel roll, the most of any block.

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

  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, kOutputSize, 1>& y,
                        Eigen::Matrix<double, kOutputSize, kInputSize>& jacobian) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<double> q = data->Configuration<double>(knots[j], x);
    multibody::Data& work = FullBodyWorkspace<double>(model);
    multibody::ForwardKinematics(model, work, q);
    y = multibody::FramePosition(model, work, foot_frames[j]);
    KnotCoordinateDerivative(q.segment<4>(3), x.segment<3>(3),
                             FrameLinearJacobian(model, work, foot_frames[j]), jacobian);
  }
};

}  // namespace caper::opt
