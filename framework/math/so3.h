#pragma once

// The rotation group SO(3) and its Lie algebra so(3).
//
// Conventions
// - A rotation vector w = theta * axis (radians, right-handed) stands for the rotation Exp(w).
// - Hat(w) is the skew matrix with Hat(w) * x = w.cross(x); Vee is its inverse on skew matrices.
// - Everything taking or returning a rotation uses `Eigen::Matrix<T, 3, 3>` (column vectors are
//   rotated by R * x). Quaternions are stored (x, y, z, w), scalar last.
// - Functions are templates on the scalar, so `double` and `Eigen::AutoDiffScalar` (dynamic or
//   fixed-size derivatives) both work. Branches are taken on the *value* of a scalar
//   (`ScalarValue`), and each branch is a smooth formula (a truncated Taylor series near a
//   singular point), so AutoDiff derivatives are exact on both sides of a branch point.
// - Nothing here allocates on the heap.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include <Eigen/Core>

#include "framework/math/scalar.h"

namespace caper::math {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vector4 = Eigen::Matrix<T, 4, 1>;

namespace internal {

// Below this squared angle (theta < 1e-3) Exp uses its Taylor series; the first dropped term is
// theta^6 / 5040 < 1e-21, far below double round-off.
inline constexpr double kExpSeriesThetaSq = 1e-6;
// Below this squared angle (theta < 1e-2) the Jacobians use their series; first dropped term
// < 3e-18.
inline constexpr double kJacobianSeriesThetaSq = 1e-4;
// Log uses its series in u = tan(theta) below u^2 = 1e-6; the first dropped term is u^6 / 7.
inline constexpr double kLogSeriesTanSq = 1e-6;

template <typename Derived>
constexpr void CheckVector3() {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 1,
                "expected a 3-vector");
}

template <typename Derived>
constexpr void CheckMatrix3() {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3,
                "expected a 3x3 matrix");
}

}  // namespace internal

/// Hat(w): the skew-symmetric matrix with Hat(w) * x = w x x.
template <typename Derived>
Matrix3<typename Derived::Scalar> Hat(const Eigen::MatrixBase<Derived>& w_in) {
  internal::CheckVector3<Derived>();
  using T = typename Derived::Scalar;
  const Vector3<T> w = w_in;  // evaluates expressions once
  Matrix3<T> S;
  S << T(0), -w(2), w(1),  //
      w(2), T(0), -w(0),   //
      -w(1), w(0), T(0);
  return S;
}

/// Vee(S) of the skew part (S - S^T) / 2 of any 3x3 matrix S; Vee(Hat(w)) = w exactly.
template <typename Derived>
Vector3<typename Derived::Scalar> Vee(const Eigen::MatrixBase<Derived>& S_in) {
  internal::CheckMatrix3<Derived>();
  using T = typename Derived::Scalar;
  const Matrix3<T> S = S_in;  // evaluates expressions once
  return Vector3<T>((S(2, 1) - S(1, 2)) / T(2), (S(0, 2) - S(2, 0)) / T(2),
                    (S(1, 0) - S(0, 1)) / T(2));
}

/// Exp(w) = I + sin(theta)/theta Hat(w) + (1 - cos(theta))/theta^2 Hat(w)^2, theta = |w|
/// (Rodrigues). Exactly orthogonal up to round-off; Taylor series below theta = 1e-3.
template <typename Derived>
Matrix3<typename Derived::Scalar> Exp(const Eigen::MatrixBase<Derived>& w) {
  internal::CheckVector3<Derived>();
  using T = typename Derived::Scalar;
  using std::sin;
  using std::sqrt;
  const T theta_sq = w.squaredNorm();
  T a;  // sin(theta) / theta
  T b;  // (1 - cos(theta)) / theta^2
  if (ScalarValue(theta_sq) < internal::kExpSeriesThetaSq) {
    a = T(1) - theta_sq / T(6) * (T(1) - theta_sq / T(20));
    b = T(0.5) - theta_sq / T(24) * (T(1) - theta_sq / T(30));
  } else {
    const T theta = sqrt(theta_sq);
    // 1 - cos(theta) = 2 sin^2(theta / 2) keeps full relative precision at small angles.
    const T half_sin = sin(theta / T(2));
    a = sin(theta) / theta;
    b = T(2) * half_sin * half_sin / theta_sq;
  }
  const Matrix3<T> W = Hat(w);
  return Matrix3<T>::Identity() + a * W + b * (W * W);
}

/// The 4th-order Taylor exponential of the paper's eq. (3):
///   ExpTaylor4(w) = I + W + W^2/2 + W^3/6 + W^4/24,  W = Hat(w).
/// Evaluated through W^3 = -theta^2 W and W^4 = -theta^2 W^2 as
///   I + (1 - theta^2/6) W + (1/2 - theta^2/24) W^2,
/// which is the same polynomial. It is not orthogonal: with K = W / theta,
///   T^T T - I = (theta^6/72 - theta^8/576) K^2,
/// and K^2 has eigenvalues {0, -1, -1}, so in the spectral norm (see OrthogonalityError)
///   |T^T T - I|_2 = theta^6/72 (1 - theta^2/8)   (the Frobenius norm is sqrt(2) times that).
template <typename Derived>
Matrix3<typename Derived::Scalar> ExpTaylor4(const Eigen::MatrixBase<Derived>& w) {
  internal::CheckVector3<Derived>();
  using T = typename Derived::Scalar;
  const T theta_sq = w.squaredNorm();
  const Matrix3<T> W = Hat(w);
  return Matrix3<T>::Identity() + (T(1) - theta_sq / T(6)) * W +
         (T(0.5) - theta_sq / T(24)) * (W * W);
}

/// Log(R): the rotation vector w with Exp(w) = R and |w| <= pi.
///
/// Works from the skew part v = Vee(R) (= sin(theta) axis) and c = (trace(R) - 1)/2 (= cos theta)
/// and never assumes R^T R = I, so it is safe on optimizer iterates that are only nearly
/// orthogonal: the angle is atan2(|v|, c), which needs no clamping of the cosine and is well
/// conditioned at every angle; for R = R0 + E the result is Log(R0) + O(|E|).
/// - theta < ~134 deg: w = atan2(|v|, c) / |v| * v, with the factor as a series in
///   tan^2(theta) = |v|^2 / c^2 below tan(theta) = 1e-3 (exact derivatives at R = I).
/// - theta > ~134 deg: |v| is small and its direction noisy, so the axis is read from the
///   symmetric part, (R + R^T)/2 - cI = (1 - c) axis axis^T (its column with the largest diagonal
///   entry, normalized), and
///   only its sign from v. At theta = pi exactly either sign is returned (both are correct).
/// Never returns NaN for finite input; for a matrix far from any rotation it returns a finite,
/// meaningless vector.
template <typename Derived>
Vector3<typename Derived::Scalar> Log(const Eigen::MatrixBase<Derived>& R_in) {
  internal::CheckMatrix3<Derived>();
  using T = typename Derived::Scalar;
  const Matrix3<T> R = R_in;  // evaluates expressions once
  using std::atan2;
  using std::sqrt;
  const Vector3<T> v = Vee(R);
  const T c = (R.trace() - T(1)) / T(2);
  const T s_sq = v.squaredNorm();
  const double c_value = ScalarValue(c);
  const double s_sq_value = ScalarValue(s_sq);

  // theta >= ~134 deg, i.e. c < 0 and |v| < 1.04 |c|: axis from the symmetric part.
  if (c_value <= 0.0 && s_sq_value <= 1.07 * c_value * c_value) {
    const Matrix3<T> B = ((R + R.transpose()) / T(2) - c * Matrix3<T>::Identity()) / (T(1) - c);
    int i = 0;
    for (int k = 1; k < 3; ++k) {
      if (ScalarValue(B(k, k)) > ScalarValue(B(i, i))) i = k;
    }
    // The column is a_i * axis: normalizing it (rather than dividing by sqrt(B_ii)) keeps the
    // axis unit when R is not orthogonal.
    Vector3<T> axis = Vector3<T>::Unit(0);
    const T column_sq = B.col(i).squaredNorm();
    if (ScalarValue(column_sq) > 0.0) axis = B.col(i) / sqrt(column_sq);
    T sin_theta = axis.dot(v);
    if (ScalarValue(sin_theta) < 0.0) {
      axis = -axis;
      sin_theta = -sin_theta;
    }
    return atan2(sin_theta, c) * axis;
  }
  if (c_value > 0.0 && s_sq_value < internal::kLogSeriesTanSq * c_value * c_value) {
    // atan2(s, c) / s = atan(u) / (u c), u = s / c, as a series in u^2.
    const T u_sq = s_sq / (c * c);
    const T factor = (T(1) - u_sq / T(3) + u_sq * u_sq / T(5)) / c;
    return factor * v;
  }
  const T s = sqrt(s_sq);
  const T theta = atan2(s, c);  // as T: Eigen's AutoDiff atan2 returns dynamic-size derivatives
  return (theta / s) * v;
}

/// RotationError(R_ref, R) = Vee(Log(R_ref^T R)): the rotation vector taking R_ref to R, in the
/// frame of R_ref (the paper's e_R). Either argument may be `double` and the other AutoDiff.
template <typename DerivedRef, typename Derived>
auto RotationError(const Eigen::MatrixBase<DerivedRef>& R_ref,
                   const Eigen::MatrixBase<Derived>& R) {
  internal::CheckMatrix3<DerivedRef>();
  internal::CheckMatrix3<Derived>();
  using S1 = typename DerivedRef::Scalar;
  using S2 = typename Derived::Scalar;
  using T = std::conditional_t<std::is_arithmetic_v<S1>, S2, S1>;
  const Matrix3<T> relative = R_ref.template cast<T>().transpose() * R.template cast<T>();
  return Log(relative);
}

/// The right Jacobian of Exp, Jr(w), with Exp(w + d) = Exp(w) Exp(Jr(w) d) + O(|d|^2):
///   Jr(w) = I - (1 - cos theta)/theta^2 W + (theta - sin theta)/theta^3 W^2,  W = Hat(w).
/// Series below theta = 1e-2.
template <typename Derived>
Matrix3<typename Derived::Scalar> RightJacobian(const Eigen::MatrixBase<Derived>& w) {
  internal::CheckVector3<Derived>();
  using T = typename Derived::Scalar;
  using std::sin;
  using std::sqrt;
  const T theta_sq = w.squaredNorm();
  T b;  // (1 - cos theta) / theta^2
  T c;  // (theta - sin theta) / theta^3
  if (ScalarValue(theta_sq) < internal::kJacobianSeriesThetaSq) {
    b = T(0.5) - theta_sq / T(24) * (T(1) - theta_sq / T(30));
    c = T(1) / T(6) - theta_sq / T(120) * (T(1) - theta_sq / T(42));
  } else {
    const T theta = sqrt(theta_sq);
    const T half_sin = sin(theta / T(2));
    b = T(2) * half_sin * half_sin / theta_sq;
    c = (theta - sin(theta)) / (theta_sq * theta);
  }
  const Matrix3<T> W = Hat(w);
  return Matrix3<T>::Identity() - b * W + c * (W * W);
}

/// The inverse of the right Jacobian, valid for |w| < 2 pi (Jr is singular at 2 pi):
///   Jr(w)^-1 = I + W/2 + (1/theta^2 - (1 + cos theta)/(2 theta sin theta)) W^2.
/// Series below theta = 1e-2.
template <typename Derived>
Matrix3<typename Derived::Scalar> RightJacobianInverse(const Eigen::MatrixBase<Derived>& w) {
  internal::CheckVector3<Derived>();
  using T = typename Derived::Scalar;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta_sq = w.squaredNorm();
  T d;
  if (ScalarValue(theta_sq) < internal::kJacobianSeriesThetaSq) {
    d = T(1) / T(12) + theta_sq / T(720) * (T(1) + theta_sq / T(42));
  } else {
    const T theta = sqrt(theta_sq);
    d = T(1) / theta_sq - (T(1) + cos(theta)) / (T(2) * theta * sin(theta));
  }
  const Matrix3<T> W = Hat(w);
  return Matrix3<T>::Identity() + W / T(2) + d * (W * W);
}

/// The rotation matrix of the quaternion q = (x, y, z, w). q need not be unit: the result is
/// the rotation of q / |q|. Throws nothing; q = 0 gives NaN.
template <typename Derived>
Matrix3<typename Derived::Scalar> QuaternionToRotation(const Eigen::MatrixBase<Derived>& q) {
  static_assert(Derived::RowsAtCompileTime == 4 && Derived::ColsAtCompileTime == 1,
                "expected a 4-vector (x, y, z, w)");
  using T = typename Derived::Scalar;
  const Vector3<T> u = q.template head<3>();
  const Matrix3<T> U = Hat(u);
  const T scale = T(2) / q.squaredNorm();
  return Matrix3<T>::Identity() + scale * (q(3) * U + U * U);
}

/// The unit quaternion (x, y, z, w) of a rotation matrix, with w >= 0 (Shepperd's method: the
/// largest of the four squared components is computed first, so it is accurate at every angle).
template <typename Derived>
Vector4<typename Derived::Scalar> RotationToQuaternion(const Eigen::MatrixBase<Derived>& R_in) {
  internal::CheckMatrix3<Derived>();
  using T = typename Derived::Scalar;
  const Matrix3<T> R = R_in;  // evaluates expressions once
  using std::sqrt;
  const T trace = R.trace();
  // 4 q_k^2 - 1 for w and x, y, z: trace and 2 R_kk - trace.
  int best = 3;
  double best_value = ScalarValue(trace);
  for (int k = 0; k < 3; ++k) {
    const double value = ScalarValue(T(2) * R(k, k) - trace);
    if (value > best_value) {
      best = k;
      best_value = value;
    }
  }
  Vector4<T> q;
  if (best == 3) {
    const T r = sqrt(T(1) + trace);  // 2 |w|
    q << (R(2, 1) - R(1, 2)) / (T(2) * r), (R(0, 2) - R(2, 0)) / (T(2) * r),
        (R(1, 0) - R(0, 1)) / (T(2) * r), r / T(2);
  } else {
    const int i = best;
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    const T r = sqrt(T(1) + T(2) * R(i, i) - trace);  // 2 |q_i|
    q(i) = r / T(2);
    q(j) = (R(j, i) + R(i, j)) / (T(2) * r);
    q(k) = (R(k, i) + R(i, k)) / (T(2) * r);
    q(3) = (R(k, j) - R(j, k)) / (T(2) * r);
  }
  if (ScalarValue(q(3)) < 0.0) q = -q;
  return q / q.norm();
}

/// The rotation nearest to M in the Frobenius norm, U diag(1, 1, det(U V^T)) V^T from the SVD
/// M = U S V^T. Throws std::invalid_argument if M has a non-finite entry. `double` only.
Matrix3<double> ProjectToRotation(const Matrix3<double>& M);

/// |M^T M - I|_2, the spectral norm (largest absolute eigenvalue of the symmetric M^T M - I):
/// 0 for a rotation (up to round-off). `double` only.
double OrthogonalityError(const Matrix3<double>& M);

/// An angle (rad) wrapped into [−π, π]: the difference of two headings as a turn.
inline double WrapToPi(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

/// Heading of a body-to-world rotation: the world-z angle of the body x axis, atan2(R₁₀, R₀₀)
/// in (−π, π] (rad).
inline double Heading(const Eigen::Matrix3d& rotation) {
  return std::atan2(rotation(1, 0), rotation(0, 0));
}

/// Tilt of a body-to-world rotation: the angle between the body z axis and world z, in [0, π]
/// (rad).
inline double Tilt(const Eigen::Matrix3d& rotation) {
  return std::acos(std::clamp(rotation(2, 2), -1.0, 1.0));
}

}  // namespace caper::math
