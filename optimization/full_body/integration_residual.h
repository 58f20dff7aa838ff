#pragma once

// The configuration update of the transcription, the step of knot_step.h (the base on SE(3), or
// with world_frame_step on SO(3) × R³; the joints Euclidean), in the knot coordinates of
// knot_configuration.h:
//   p_{k+1} − p_k − R_k G(ω dt) ν dt = 0                         (base position, world),
//   vee(skew(E)) = 0, E = Exp(−δ_{k+1}) · R_ref,k+1ᵀ R_ref,k · Exp(δ_k) · Exp(ω dt)   (orientation:
//       the axis times sin of E's angle, zero at E = I; within one step |angle| << π, so this is
//       the same condition as Log(E) = 0 with the same Jacobian there, and needs no atan2),
//   q_j,k+1 − q_j,k − q̇_j,k+1 dt = 0,
// with [ν; ω] the base part of v_{k+1} (body frame), R_k = R_ref,k Exp(δ_k), and G = J_l = J_r(−·)
// (the translation part of the SE(3) exponential) or, world-frame, G = Exp: R_k Exp(ω dt) = R_{k+1}
// and the base moves by its world velocity R_{k+1} ν.
// Inputs (54): [x_k (18); x_{k+1} (18); v_{k+1} (18)]. Output: 18. Second derivatives involve
// only δ_k, δ_{k+1} and the base part [ν; ω] of v_{k+1}; p and the joints enter linearly
// (PartialHessianKnotSet's kHessianInputs and kLinearInputs). The first derivatives: AutoDiff
// over those 12 inputs only, the linear ones' constant columns (±I, −dt I) written out
// (ValueAndJacobian; 54 AutoDiff directions took 5.1 ms a Jacobian on the barrel roll).

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "framework/math/so3.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

struct IntegrationResidual {
  static constexpr int kInputSize = 2 * kFbKnotSize + kFbVelocitySize;
  static constexpr int kOutputSize = kFbKnotSize;
  static constexpr std::array<int, 12> kHessianInputs{3, 4, 5, 21, 22, 23, 36, 37, 38, 39, 40, 41};
  static constexpr std::array<int, 42> kLinearInputs = [] {
    std::array<int, 42> linear{};
    int n = 0;
    for (int i = 0; i < kInputSize; ++i) {
      const bool hessian = (i >= 3 && i < 6) || (i >= 21 && i < 24) || (i >= 36 && i < 42);
      if (!hessian) linear[n++] = i;
    }
    return linear;
  }();

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;  // k of each row block (couples k and k + 1)

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const int k = knots[j];
    const T dt(data->Dt(k));
    const Eigen::Matrix<T, 3, 1> p0 = x.template segment<3>(0);
    const Eigen::Matrix<T, 3, 1> d0 = x.template segment<3>(3);
    const Eigen::Matrix<T, 3, 1> p1 = x.template segment<3>(kFbKnotSize);
    const Eigen::Matrix<T, 3, 1> d1 = x.template segment<3>(kFbKnotSize + 3);
    const int iv = 2 * kFbKnotSize;
    const Eigen::Matrix<T, 3, 1> nu = x.template segment<3>(iv) * dt;
    const Eigen::Matrix<T, 3, 1> omega = x.template segment<3>(iv + 3) * dt;
    const Eigen::Matrix<T, 3, 3> rk =
        data->reference_rotation[k].template cast<T>() * math::Exp(d0);
    y.template head<3>() =
        p1 - p0 -
        rk * ((data->world_frame_step ? math::Exp(omega)
                                      : math::RightJacobian(Eigen::Matrix<T, 3, 1>(-omega))) *
              nu);
    const Eigen::Matrix3d relative_ref =
        data->reference_rotation[k + 1].transpose() * data->reference_rotation[k];
    const Eigen::Matrix<T, 3, 3> relative = math::Exp(Eigen::Matrix<T, 3, 1>(-d1)) *
                                            relative_ref.template cast<T>() * math::Exp(d0) *
                                            math::Exp(omega);
    y.template segment<3>(3) = math::Vee(relative);
    y.template tail<kFbJoints>() = x.template segment<kFbJoints>(kFbKnotSize + 6) -
                                   x.template segment<kFbJoints>(6) -
                                   x.template segment<kFbJoints>(iv + 6) * dt;
  }

  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, kOutputSize, 1>& y,
                        Eigen::Matrix<double, kOutputSize, kInputSize>& jacobian) const {
    constexpr int kK = static_cast<int>(kHessianInputs.size());
    using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, kK, 1>>;
    Eigen::Matrix<Scalar, kInputSize, 1> ax;
    for (int i = 0; i < kInputSize; ++i) ax[i] = Scalar(x[i], Eigen::Matrix<double, kK, 1>::Zero());
    for (int n = 0; n < kK; ++n) ax[kHessianInputs[n]].derivatives()[n] = 1.0;
    Eigen::Matrix<Scalar, kOutputSize, 1> ay;
    (*this)(j, ax, ay);
    jacobian.setZero();
    for (int r = 0; r < kOutputSize; ++r) {
      y[r] = ay[r].value();
      for (int n = 0; n < kK; ++n) jacobian(r, kHessianInputs[n]) = ay[r].derivatives()[n];
    }
    const double dt = data->Dt(knots[j]);
    constexpr int iv = 2 * kFbKnotSize;
    jacobian.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();           // p_k
    jacobian.block<3, 3>(0, kFbKnotSize) = Eigen::Matrix3d::Identity();  // p_{k+1}
    for (int i = 0; i < kFbJoints; ++i) {
      jacobian(6 + i, 6 + i) = -1.0;               // q_j,k
      jacobian(6 + i, kFbKnotSize + 6 + i) = 1.0;  // q_j,k+1
      jacobian(6 + i, iv + 6 + i) = -dt;           // q̇_j,k+1
    }
  }
};

/// IntegrationResidual without its base-position rows (15 outputs: orientation, joints), for the
/// momentum transcription, where the COM's trapezoid step moves the base instead
/// (CentroidalMomentumConstraint with com_step).
struct RotationAndJointStep {
  static constexpr int kInputSize = IntegrationResidual::kInputSize;
  static constexpr int kOutputSize = IntegrationResidual::kOutputSize - 3;
  static constexpr auto kHessianInputs = IntegrationResidual::kHessianInputs;
  static constexpr auto kLinearInputs = IntegrationResidual::kLinearInputs;

  IntegrationResidual step;

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    Eigen::Matrix<T, IntegrationResidual::kOutputSize, 1> all;
    step(j, x, all);
    y = all.template tail<kOutputSize>();
  }

  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, kOutputSize, 1>& y,
                        Eigen::Matrix<double, kOutputSize, kInputSize>& jacobian) const {
    Eigen::Matrix<double, IntegrationResidual::kOutputSize, 1> all;
    Eigen::Matrix<double, IntegrationResidual::kOutputSize, kInputSize> all_jacobian;
    step.ValueAndJacobian(j, x, all, all_jacobian);
    y = all.tail<kOutputSize>();
    jacobian = all_jacobian.bottomRows<kOutputSize>();
  }
};

}  // namespace caper::opt
