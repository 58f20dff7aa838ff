#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "framework/math/scalar.h"

namespace caper::srb {

// Parameters of a single rigid body standing in for the whole robot: mass m (kg), rotational
// inertia I_b about the centre of mass in body axes (kg·m²), and the gravity vector g in world
// coordinates (m/s², default (0, 0, -9.81)). I_b⁻¹ is kept alongside I_b.
//
// T is the scalar type (double or Eigen::AutoDiffScalar); cast<U>() converts.
template <typename T = double>
class SrbModel {
 public:
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;

  // Throws std::invalid_argument unless mass is positive and finite, inertia is symmetric (to
  // 1e-9 relative) and positive definite, and gravity is finite.
  SrbModel(const T& mass, const Matrix3& inertia, const Vector3& gravity = DefaultGravity())
      : mass_(mass), inertia_(inertia), gravity_(gravity) {
    const double m = math::ScalarValue(mass);
    if (!(m > 0.0) || !std::isfinite(m)) {
      throw std::invalid_argument("SrbModel: mass must be positive and finite, got " +
                                  std::to_string(m));
    }
    Eigen::Matrix3d values;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) values(i, j) = math::ScalarValue(inertia(i, j));
    }
    if (!values.allFinite() || (values - values.transpose()).norm() > 1e-9 * values.norm()) {
      throw std::invalid_argument("SrbModel: inertia must be finite and symmetric");
    }
    if (Eigen::LLT<Eigen::Matrix3d>(values).info() != Eigen::Success) {
      throw std::invalid_argument("SrbModel: inertia must be positive definite");
    }
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(math::ScalarValue(gravity(i)))) {
        throw std::invalid_argument("SrbModel: gravity must be finite");
      }
    }
    inertia_inverse_ = inertia_.inverse();
  }

  static Vector3 DefaultGravity() { return Vector3(T(0.0), T(0.0), T(-9.81)); }

  const T& mass() const { return mass_; }
  const Matrix3& inertia() const { return inertia_; }
  const Matrix3& inertia_inverse() const { return inertia_inverse_; }
  const Vector3& gravity() const { return gravity_; }

  template <typename U>
  SrbModel<U> cast() const {
    return SrbModel<U>(U(mass_), inertia_.template cast<U>(), gravity_.template cast<U>());
  }

 private:
  T mass_;
  Matrix3 inertia_;
  Matrix3 inertia_inverse_;
  Vector3 gravity_;
};

}  // namespace caper::srb
