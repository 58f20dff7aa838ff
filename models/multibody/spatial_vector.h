#pragma once

// Spatial (6D) motion and force vectors after Featherstone, "Rigid Body Dynamics Algorithms" ch. 2.
//
// Ordering convention used throughout caper::multibody: LINEAR FIRST.
//   motion m = [v; w]: v the linear velocity of the point at the frame's origin, w the angular
//   velocity. force  f = [f; n]: f the force, n the moment about the frame's origin.
// Both are expressed in the coordinates of one frame (usually a body frame).

#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace caper::multibody {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;
template <typename T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using MatrixX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <typename T>
using Matrix6X = Eigen::Matrix<T, 6, Eigen::Dynamic>;
template <typename T>
using Matrix3X = Eigen::Matrix<T, 3, Eigen::Dynamic>;

/// The type of the vector arguments of the algorithms: T is deduced from the Data argument only, so
/// Eigen expressions (e.g. VectorXd::Zero(nv)) convert to a temporary vector.
template <typename T>
using InputVector = std::type_identity_t<VectorX<T>>;

/// The skew-symmetric matrix [x]: [x] y = x × y.
template <typename T>
Matrix3<T> Skew(const Vector3<T>& x) {
  Matrix3<T> s;
  s << T(0), -x.z(), x.y(), x.z(), T(0), -x.x(), -x.y(), x.x(), T(0);
  return s;
}

/// Motion cross product m1 ×m m2 = [w1 × v2 + v1 × w2; w1 × w2] (the derivative of a motion vector
/// m2 carried by a frame moving with m1).
template <typename T>
Vector6<T> CrossMotion(const Vector6<T>& m1, const Vector6<T>& m2) {
  Vector6<T> out;
  const Vector3<T> v1 = m1.template head<3>(), w1 = m1.template tail<3>();
  const Vector3<T> v2 = m2.template head<3>(), w2 = m2.template tail<3>();
  out.template head<3>() = w1.cross(v2) + v1.cross(w2);
  out.template tail<3>() = w1.cross(w2);
  return out;
}

/// Force cross product m ×* f = [w × f; w × n + v × f] (= -(m ×m)^T f).
template <typename T>
Vector6<T> CrossForce(const Vector6<T>& m, const Vector6<T>& f) {
  Vector6<T> out;
  const Vector3<T> v = m.template head<3>(), w = m.template tail<3>();
  const Vector3<T> fl = f.template head<3>(), n = f.template tail<3>();
  out.template head<3>() = w.cross(fl);
  out.template tail<3>() = w.cross(n) + v.cross(fl);
  return out;
}

}  // namespace caper::multibody
