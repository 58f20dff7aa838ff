#pragma once

// The full-body transcription's per-knot coordinates and the small templated helpers every
// per-knot function shares.
//
// Knot coordinates (18): x = [p (3, base origin, world); δ (3); q_j (12)], with the base
// orientation
//   R_k = R_ref,k · Exp(δ_k)
// about the SRB reference R_ref,k of that knot. δ stays small (it is the tracking error), so the
// parameterization has no singularity however many turns R_ref makes (720° flips, 90° spins): the
// unit quaternion of R_k is quat_ref,k ⊗ QuaternionExp(δ_k), and QuaternionExp switches to its
// Taylor series near δ = 0 so AutoDiff derivatives are exact there too.

#include <array>
#include <memory>

#include <Eigen/Core>

#include "framework/math/scalar.h"
#include "framework/math/so3.h"
#include "models/multibody/data.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/model.h"

namespace caper::opt {

inline constexpr int kFbKnotSize = 18;  // p, δ, 12 joints (the A1; see CheckModel)
inline constexpr int kFbVelocitySize = 18;
inline constexpr int kFbJoints = 12;

/// For PartialHessianKnotSet: a function of the world points of the robot at x_k alone (foot,
/// COM) is affine in p (the points move with it) and nonlinear in δ and the joints.
inline constexpr std::array<int, 3> kFbPositionInputs{0, 1, 2};
inline constexpr std::array<int, 15> kFbRotationAndJointInputs{3,  4,  5,  6,  7,  8,  9, 10,
                                                               11, 12, 13, 14, 15, 16, 17};

/// The unit quaternion (x, y, z, w) of Exp(δ): [sin(θ/2) δ/θ; cos(θ/2)], θ = |δ|, with the series
/// sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840, cos(θ/2) = 1 − θ²/8 + θ⁴/384 below θ² = 1e-6 (first
/// dropped terms < 1e-20).
template <typename T>
Eigen::Matrix<T, 4, 1> QuaternionExp(const Eigen::Matrix<T, 3, 1>& delta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta_sq = delta.squaredNorm();
  T s;
  T c;
  if (math::ScalarValue(theta_sq) < 1e-6) {
    s = T(0.5) - theta_sq / T(48) + theta_sq * theta_sq / T(3840);
    c = T(1) - theta_sq / T(8) + theta_sq * theta_sq / T(384);
  } else {
    const T theta = sqrt(theta_sq);
    s = sin(theta / T(2)) / theta;
    c = cos(theta / T(2));
  }
  Eigen::Matrix<T, 4, 1> out;
  out << s * delta[0], s * delta[1], s * delta[2], c;
  return out;
}

/// Hamilton product a ⊗ b of quaternions stored (x, y, z, w); a may be double.
template <typename A, typename B>
auto QuaternionMultiply(const Eigen::Matrix<A, 4, 1>& a, const Eigen::Matrix<B, 4, 1>& b) {
  using T = std::conditional_t<std::is_arithmetic_v<A>, B, A>;
  const T ax(a[0]), ay(a[1]), az(a[2]), aw(a[3]);
  Eigen::Matrix<T, 4, 1> out;
  out << aw * b[0] + ax * b[3] + ay * b[2] - az * b[1],  //
      aw * b[1] - ax * b[2] + ay * b[3] + az * b[0],     //
      aw * b[2] + ax * b[1] - ay * b[0] + az * b[3],     //
      aw * b[3] - ax * b[0] - ay * b[1] - az * b[2];
  return out;
}

/// The model's q (nq = 19) of the knot coordinates x (the first 18 entries of `x` from `offset`).
template <typename T, typename Derived>
multibody::VectorX<T> ConfigurationFromKnot(const Eigen::Vector4d& reference_quaternion,
                                            const Eigen::MatrixBase<Derived>& x, int offset) {
  multibody::VectorX<T> q(kFbKnotSize + 1);
  q.template head<3>() = x.template segment<3>(offset);
  const Eigen::Matrix<T, 3, 1> delta = x.template segment<3>(offset + 3);
  q.template segment<4>(3) = QuaternionMultiply(reference_quaternion, QuaternionExp(delta));
  q.template tail<kFbJoints>() = x.template segment<kFbJoints>(offset + 6);
  return q;
}

/// ∂f/∂x at knot coordinates x from ∂f/∂ν, the derivative of f(q) along the model's tangent at
/// q = ConfigurationFromKnot(x) (base velocity and rate in the base frame, then the joints):
///   ∂f/∂x = ∂f/∂ν · blockdiag(Rᵀ, J_r(δ), I),
/// R the base rotation of q, δ = x[3:6] (moving p by dp moves the base by Rᵀdp in its frame;
/// δ + dδ turns it by Exp(J_r(δ) dδ)). For the analytic Jacobians of per-knot functions of q.
template <typename Tangent, typename Knot>
void KnotCoordinateDerivative(const Eigen::Vector4d& base_quaternion, const Eigen::Vector3d& delta,
                              const Eigen::MatrixBase<Tangent>& d_tangent,
                              const Eigen::MatrixBase<Knot>& d_knot) {
  auto& out = const_cast<Eigen::MatrixBase<Knot>&>(d_knot);  // Eigen's idiom for outputs
  out.template leftCols<3>().noalias() =
      d_tangent.template leftCols<3>() * math::QuaternionToRotation(base_quaternion).transpose();
  out.template middleCols<3>(3).noalias() =
      d_tangent.template middleCols<3>(3) * math::RightJacobian(delta);
  out.template rightCols<kFbJoints>() = d_tangent.template rightCols<kFbJoints>();
}

/// Frame `frame_id`'s LOCAL_WORLD_ALIGNED Jacobian (6 × nv: linear rows, the ∂f/∂ν of its world
/// position for KnotCoordinateDerivative, then angular), from `work`'s placements (run the
/// forward kinematics first). A per-thread buffer, sized once: valid until this thread's next
/// call.
inline const multibody::Matrix6X<double>& FrameWorldJacobian(const multibody::Model& model,
                                                             multibody::Data& work, int frame_id) {
  thread_local multibody::Matrix6X<double> jacobian;
  multibody::FrameJacobian(model, work, frame_id, multibody::ReferenceFrame::kLocalWorldAligned,
                           jacobian);
  return jacobian;
}

/// Its linear rows (3 × nv), the same buffer.
inline auto FrameLinearJacobian(const multibody::Model& model, multibody::Data& work,
                                int frame_id) {
  return FrameWorldJacobian(model, work, frame_id).topRows<3>();
}

/// A DataTpl<T> per thread and scalar type, built once for `model` (per-knot functors run many
/// times per iteration; a fresh AutoDiff workspace would cost more than the algorithms).
template <typename T>
multibody::DataTpl<T>& FullBodyWorkspace(const multibody::Model& model) {
  thread_local std::unique_ptr<multibody::DataTpl<T>> data;
  thread_local const multibody::Model* owner = nullptr;
  thread_local int owner_nv = -1;
  if (!data || owner != &model || owner_nv != model.nv) {
    data = std::make_unique<multibody::DataTpl<T>>(model);
    owner = &model;
    owner_nv = model.nv;
  }
  return *data;
}

}  // namespace caper::opt
