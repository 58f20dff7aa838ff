#pragma once

// Hand-written first derivatives of the dynamics residual's parts (dynamics_residual.h), the
// default of FullBodyDynamicsConstraint: the AutoDiff Jacobian of InverseDynamicsResidual (54
// directions through the RNEA) was ~1/3 of a full-body solve. Kept: the AutoDiff functors, as the
// reference the tests compare against.
//
// RNEA part, y = RNEA(q_k, v_k, a) [+ friction], a = KnotAcceleration(v_k, v_{k+1}) (knot_step.h):
//   ∂y/∂v_k = ∂τ/∂v + M ∂a/∂v_k,  ∂y/∂v_{k+1} = M ∂a/∂v_{k+1} [+ friction'],  ∂y/∂x_k = ∂τ/∂q · C,
// with ∂τ/∂q, ∂τ/∂v, M from ComputeRneaDerivativesAnalytic (Carpentier-Mansard) in the tangent
// convention M_b ← M_b Exp(ξ) (ξ = [linear; angular], base frame), and C the tangent of the knot
// coordinates [p; δ; q_j]: p (world) moves the base by ξ_lin = Rᵀ dp, and R = R_ref Exp(δ) gives
// Exp(δ + dδ) = Exp(δ) Exp(J_r(δ) dδ), so C = blockdiag(Rᵀ, J_r(δ), I).
//
// Contact part, y = J_s(q)ᵀ F, in world spatial-force form y_c = J_cᵀ f with J_c the world
// motion subspace of dof c and f = [F; p × F] (world origin), p the contact point (the foot
// centre p_f lowered by contact_depth). Moving dof j moves p with the centre, by
// dp_j = J_j,lin + J_j,ang × p_f, and the columns of j's subtree by J_j ×m J_c:
//   ∂y_c/∂ξ_j = J_c,ang · (dp_j × F) + [j ancestor of, or in, c's joint] (J_j ×m J_c) · f,
//   ∂y_c/∂F = (J_c,lin + J_c,ang × p)ᵀ (the velocity of the body's material point at p),
// non-zero only on the foot's support chain (base and its leg).
//
// A template on the scalar: double for the Jacobian, and a forward AutoDiff scalar for the exact
// Hessian (AnalyticDynamicsHessian differentiates these Jacobians once more).

#include <array>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "framework/math/so3.h"
#include "models/multibody/rnea_derivatives.h"
#include "models/multibody/spatial_vector.h"
#include "optimization/full_body/dynamics_residual.h"
#include "optimization/full_body/knot_step.h"

namespace caper::opt {

/// The model of `data`, checked: throws std::invalid_argument unless the model's first joint is
/// the free base (dofs 0-5) with 12 one-dof joints after it (the knot layout of
/// knot_configuration.h).
const multibody::Model& CheckedDynamicsModel(const std::shared_ptr<const FullBodyKnotData>& data);

template <typename T>
class AnalyticDynamicsJacobianTpl {
 public:
  using RneaInput = Eigen::Matrix<T, InverseDynamicsResidual::kInputSize, 1>;
  // Fixed-size for double; an AutoDiff scalar makes them too large for Eigen's fixed sizes, so
  // they are dynamic then (sized by the caller, once).
  using RneaJacobian =
      std::conditional_t<std::is_same_v<T, double>,
                         Eigen::Matrix<T, kFbVelocitySize, InverseDynamicsResidual::kInputSize>,
                         multibody::MatrixX<T>>;
  using ContactJacobian =
      std::conditional_t<std::is_same_v<T, double>,
                         Eigen::Matrix<T, kFbVelocitySize, ContactGeneralizedForce::kInputSize>,
                         multibody::MatrixX<T>>;
  using Residual = Eigen::Matrix<T, kFbVelocitySize, 1>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  /// Throws std::invalid_argument on a model without the knot layout (CheckedDynamicsModel).
  explicit AnalyticDynamicsJacobianTpl(std::shared_ptr<const FullBodyKnotData> data)
      : data_(std::move(data)),
        ws_(CheckedDynamicsModel(data_)),
        q_(multibody::VectorX<T>::Zero(kFbKnotSize + 1)),
        v_(multibody::VectorX<T>::Zero(kFbVelocitySize)),
        a_(multibody::VectorX<T>::Zero(kFbVelocitySize)),
        dtau_dq_(multibody::MatrixX<T>::Zero(kFbVelocitySize, kFbVelocitySize)),
        dtau_dv_(multibody::MatrixX<T>::Zero(kFbVelocitySize, kFbVelocitySize)),
        dy_dxi_(std::make_unique<Square>()),
        base_rotation_t_(Eigen::Matrix<T, 3, 3>::Identity()),
        right_jacobian_(Eigen::Matrix<T, 3, 3>::Identity()) {}

  /// InverseDynamicsResidual's value y and Jacobian (18 × 54) at transcription knot `knot` and
  /// input [x_k; v_k; v_{k+1}]. Keeps q_k's placements for Contact.
  void Rnea(int knot, const RneaInput& in, Residual& y, RneaJacobian& jacobian) const {
    constexpr int n = kFbVelocitySize;
    const multibody::Model& model = *data_->model;
    const double step = data_->Dt(knot);
    const T dt(step);
    q_ = data_->Configuration<T>(knot, in);
    const KnotVelocity<T> v_k = in.template segment<n>(kFbKnotSize);
    const KnotVelocity<T> v_next = in.template segment<n>(kFbKnotSize + n);
    v_ = v_k;
    a_ = KnotAcceleration<T>(v_k, v_next, step, data_->world_frame_step);
    KnotAccelerationBaseTerms<T>(v_k, v_next, step, data_->world_frame_step, da_base_,
                                 da_base_next_);
    multibody::ComputeRneaDerivativesAnalytic(model, ws_, q_, v_, a_, dtau_dq_, dtau_dv_);
    y = ws_.tau;

    const Vector3 delta = in.template segment<3>(3);
    base_rotation_t_ =
        math::QuaternionToRotation(Eigen::Matrix<T, 4, 1>(q_.template segment<4>(3))).transpose();
    right_jacobian_ = math::RightJacobian(delta);
    // ∂/∂x_k = ∂τ/∂q · blockdiag(Rᵀ, J_r(δ), I).
    jacobian.template leftCols<3>().noalias() = dtau_dq_.template leftCols<3>() * base_rotation_t_;
    jacobian.template middleCols<3>(3).noalias() =
        dtau_dq_.template middleCols<3>(3) * right_jacobian_;
    jacobian.template middleCols<kFbJoints>(6) = dtau_dq_.template rightCols<kFbJoints>();
    // M ∂a/∂v: ∓M/dt plus the base-linear terms of knot_step.h on M's first three columns.
    jacobian.template middleCols<n>(kFbKnotSize) = dtau_dv_ - ws_.M / dt;
    jacobian.template middleCols<6>(kFbKnotSize).noalias() +=
        ws_.M.template leftCols<3>() * da_base_;
    jacobian.template rightCols<n>() = ws_.M / dt;
    jacobian.template middleCols<6>(kFbKnotSize + n).noalias() +=
        ws_.M.template leftCols<3>() * da_base_next_;

    if (data_->joint_damping > 0.0 || data_->joint_coulomb > 0.0) {
      using std::tanh;
      for (int i = 0; i < kFbJoints; ++i) {
        const T speed = in[kFbKnotSize + n + 6 + i];
        const T t = tanh(speed / T(data_->coulomb_smoothing));
        y[6 + i] += T(data_->joint_damping) * speed + T(data_->joint_coulomb) * t;
        jacobian(6 + i, kFbKnotSize + n + 6 + i) +=
            T(data_->joint_damping) +
            T(data_->joint_coulomb) * (T(1.0) - t * t) / T(data_->coulomb_smoothing);
      }
    }
  }

  /// ContactGeneralizedForce's value and Jacobian (18 × 21, inputs [x_k; F]) of the foot frame
  /// `foot_frame` at the x_k of the last Rnea call.
  void Contact(int foot_frame, const Vector3& force, Residual& y, ContactJacobian& jacobian) const {
    using multibody::Vector6;
    const multibody::Model& model = *data_->model;
    const multibody::Frame& frame = model.frames[foot_frame];
    const Vector3 foot =
        ws_.oMi[frame.body].ActPoint(frame.placement.translation().template cast<T>());
    const Vector3 point = data_->ContactPoint<T>(foot);
    Vector6<T> f;
    f << force, point.cross(force);

    // The dof columns of the foot's support chain, root first, with their joint's depth.
    std::array<int, kFbVelocitySize> cols{};
    std::array<int, kFbVelocitySize> depth{};
    int count = 0;
    const std::vector<int>& support = model.support[frame.body];
    for (int s = 0; s < static_cast<int>(support.size()); ++s) {
      const int b = support[s];
      for (int c = 0; c < model.nv_joint[b]; ++c) {
        cols[count] = model.idx_v[b] + c;
        depth[count++] = s;
      }
    }
    std::array<Vector3, kFbVelocitySize> dp;  // the foot centre's velocity per dof
    for (int i = 0; i < count; ++i) {
      const auto jc = ws_.J.col(cols[i]);
      dp[i] = jc.template head<3>() + Vector3(jc.template tail<3>()).cross(foot);
    }

    y.setZero();
    jacobian.setZero();
    Square& dy_dxi = *dy_dxi_;
    dy_dxi.setZero();
    for (int k = 0; k < count; ++k) {
      const int ck = cols[k];
      const Vector6<T> jk = ws_.J.col(ck);
      y[ck] = jk.dot(f);
      const Vector3 jk_angular = jk.template tail<3>();
      jacobian.template block<1, 3>(ck, kFbKnotSize) =
          (jk.template head<3>() + jk_angular.cross(point)).transpose();
      for (int j = 0; j < count; ++j) {
        T d = jk_angular.dot(dp[j].cross(force));
        if (depth[j] <= depth[k]) {
          d += multibody::CrossMotion(Vector6<T>(ws_.J.col(cols[j])), jk).dot(f);
        }
        dy_dxi(ck, cols[j]) = d;
      }
    }
    jacobian.template leftCols<3>().noalias() = dy_dxi.template leftCols<3>() * base_rotation_t_;
    jacobian.template middleCols<3>(3).noalias() =
        dy_dxi.template middleCols<3>(3) * right_jacobian_;
    jacobian.template middleCols<kFbJoints>(6) = dy_dxi.template rightCols<kFbJoints>();
  }

 private:
  using Square = Eigen::Matrix<T, kFbVelocitySize, kFbVelocitySize>;

  std::shared_ptr<const FullBodyKnotData> data_;
  mutable multibody::RneaDerivativeWorkspace<T> ws_;
  mutable multibody::VectorX<T> q_, v_, a_;
  mutable multibody::MatrixX<T> dtau_dq_, dtau_dv_;
  std::unique_ptr<Square> dy_dxi_;  // Contact's ∂y/∂ξ (heap: large for AutoDiff)
  mutable Eigen::Matrix<T, 3, 3> base_rotation_t_;         // Rᵀ of the last Rnea call
  mutable Eigen::Matrix<T, 3, 3> right_jacobian_;          // J_r(δ) of the last Rnea call
  mutable Eigen::Matrix<T, 3, 6> da_base_, da_base_next_;  // KnotAccelerationBaseTerms
};

/// The double instance, the constraint's Jacobian (instantiated in analytic_dynamics_jacobian.cc).
using AnalyticDynamicsJacobian = AnalyticDynamicsJacobianTpl<double>;
extern template class AnalyticDynamicsJacobianTpl<double>;

}  // namespace caper::opt
