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
