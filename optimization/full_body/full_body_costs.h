#pragma once

// The per-knot terms of the cost (5), in the knot coordinates of knot_configuration.h:
//   ε_k (|c(q_k) − p_ref,k|² + |δ_k|² + |q_j,k − q_N^d|²)   (TrackingCost; ε_k = ε_q for
//       k = 1..N−1 and ε_N at k = N: the first six entries of (5)'s q − q_ref are the whole-body
//       COM c against the SRB's p and the trunk orientation error δ_k = Log(R_ref,kᵀ R_k), the
//       last twelve the joints against the final joint configuration),
//   ε_τ |τ_k|²                                             (TorqueCost).
// With knot steps that differ by phase (FullBodySettings::phase_dt) each running term is weighted
// by dt_k / dt, dt the task's base step, so that the sums stay the integrals they are at dt (the
// terminal term is not weighted). A phase_dt on every phase is therefore not the same problem as
// that dt: its running costs weigh dt_k / dt as much against the terminal term.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/center_of_mass.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

struct TrackingCost {
  static constexpr int kInputSize = kFbKnotSize;
  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;
  std::vector<double> weights;  // ε_k of each knot

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, 1, 1>& y) const {
    const multibody::Model& model = *data->model;
    const int k = knots[j];
    const multibody::VectorX<T> q = data->Configuration<T>(k, x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    const Eigen::Matrix<T, 3, 1> com = multibody::CenterOfMass(model, work, q);
    const T com_error = (com - data->reference_com[k].template cast<T>()).squaredNorm();
    const T rotation_error = x.template segment<3>(3).squaredNorm();
    const T joint_error =
        (x.template segment<kFbJoints>(6) - data->final_joints.template cast<T>()).squaredNorm();
    y[0] = T(weights[j]) * (com_error + rotation_error + joint_error);
  }

  /// The same with its gradient in closed form (KnotCostTerm takes it instead of AutoDiff):
  /// 2ε_k [(c − p_ref)ᵀ J_c ∂ν/∂x, δ, q_j − q_N^d], J_c the COM Jacobian in the model's tangent
  /// (KnotCoordinateDerivative). AutoDiff through the whole model's COM took 4.2 ms a gradient
  /// on the barrel roll, as long as the largest constraint block's Jacobian.
  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, 1, 1>& y,
                        Eigen::Matrix<double, 1, kInputSize>& gradient) const {
    const multibody::Model& model = *data->model;
    const int k = knots[j];
    const multibody::VectorX<double> q = data->Configuration<double>(k, x);
    multibody::Data& work = FullBodyWorkspace<double>(model);
    const multibody::Matrix3X<double>& com_jacobian =
        multibody::CenterOfMassJacobian(model, work, q);
    const Eigen::Vector3d com_error = work.com - data->reference_com[k];
    const auto delta = x.segment<3>(3);
    const Eigen::Matrix<double, kFbJoints, 1> joint_error =
        x.segment<kFbJoints>(6) - data->final_joints;
    const double w = weights[j];
    y[0] = w * (com_error.squaredNorm() + delta.squaredNorm() + joint_error.squaredNorm());
    const Eigen::Matrix<double, 1, kFbVelocitySize> d_tangent =
        (2.0 * w) * com_error.transpose() * com_jacobian;
    KnotCoordinateDerivative(q.segment<4>(3), delta, d_tangent, gradient);
    gradient.segment<3>(3) += (2.0 * w) * delta.transpose();
    gradient.segment<kFbJoints>(6) += (2.0 * w) * joint_error.transpose();
  }
};

struct TorqueCost {
  static constexpr int kInputSize = kFbJoints;
  std::vector<double> weights;  // ε_τ of each interval

  template <class T>
  void operator()(int k, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, 1, 1>& y) const {
    y[0] = T(weights[k]) * x.squaredNorm();
  }
};

}  // namespace caper::opt
