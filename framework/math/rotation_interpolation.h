#pragma once

// Interpolation between rotations, templated on the scalar like so3.h.
//
// Two kinds of path from a start rotation R0, both with constant angular velocity:
// - geodesic: towards an end rotation R1 along the shortest arc, R(s) = R0 Exp(s Log(R0^T R1)),
//   turning by at most pi;
// - along an unwrapped rotation vector phi: R(s) = R0 Exp(s phi) for any |phi|, so a turn of
//   720 deg (phi = 4 pi axis) passes the identity twice and is not the identity path.
// s is the path parameter, 0 at R0 and 1 at the end; values outside [0, 1] extrapolate.
// Angular velocities: for R(t) = R0 Exp((t / duration) phi), R^T dR/dt = Hat(phi) / duration, so
// the body-frame angular velocity is phi / duration and the world-frame one R(t) phi / duration =
// R0 phi / duration (Exp(s phi) phi = phi), both constant along the path.

#include <stdexcept>
#include <string>
#include <type_traits>

#include "framework/math/so3.h"

namespace caper::math {

/// R(s) = R0 Exp(s phi): rotation at parameter s along the rotation vector phi (any length).
template <typename DerivedR, typename DerivedPhi>
Matrix3<typename DerivedR::Scalar> RotationVectorInterpolation(
    const Eigen::MatrixBase<DerivedR>& R0, const Eigen::MatrixBase<DerivedPhi>& phi,
    const typename DerivedR::Scalar& s) {
  static_assert(std::is_same_v<typename DerivedR::Scalar, typename DerivedPhi::Scalar>,
                "R0 and phi must have the same scalar type");
  using T = typename DerivedR::Scalar;
  const Vector3<T> step = s * phi;
  return R0 * Exp(step);
}

/// R(s) = R0 Exp(s Log(R0^T R1)): the geodesic from R0 (s = 0) to R1 (s = 1). When R0^T R1 is a
/// half turn the direction is either of the two (see Log).
template <typename Derived0, typename Derived1>
Matrix3<typename Derived0::Scalar> GeodesicInterpolation(const Eigen::MatrixBase<Derived0>& R0,
                                                         const Eigen::MatrixBase<Derived1>& R1,
                                                         const typename Derived0::Scalar& s) {
  static_assert(std::is_same_v<typename Derived0::Scalar, typename Derived1::Scalar>,
                "R0 and R1 must have the same scalar type");
  using T = typename Derived0::Scalar;
  const Matrix3<T> relative = R0.transpose() * R1;
  const Vector3<T> phi = Log(relative);
  return RotationVectorInterpolation(R0, phi, s);
}

/// The body-frame angular velocity phi / duration of the path R0 Exp((t / duration) phi).
/// Throws std::invalid_argument if duration is not positive.
template <typename DerivedPhi>
Vector3<typename DerivedPhi::Scalar> RotationVectorBodyAngularVelocity(
    const Eigen::MatrixBase<DerivedPhi>& phi, const typename DerivedPhi::Scalar& duration) {
  if (!(ScalarValue(duration) > 0.0)) {
    throw std::invalid_argument(
        "RotationVectorBodyAngularVelocity: duration must be positive, got " +
        std::to_string(ScalarValue(duration)));
  }
  return phi / duration;
}

/// The world-frame angular velocity R0 phi / duration of the same path.
/// Throws std::invalid_argument if duration is not positive.
template <typename DerivedR, typename DerivedPhi>
Vector3<typename DerivedR::Scalar> RotationVectorWorldAngularVelocity(
    const Eigen::MatrixBase<DerivedR>& R0, const Eigen::MatrixBase<DerivedPhi>& phi,
    const typename DerivedR::Scalar& duration) {
  if (!(ScalarValue(duration) > 0.0)) {
    throw std::invalid_argument(
        "RotationVectorWorldAngularVelocity: duration must be positive, got " +
        std::to_string(ScalarValue(duration)));
  }
  return R0 * phi / duration;
}

}  // namespace caper::math
