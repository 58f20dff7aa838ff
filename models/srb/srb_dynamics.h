#pragma once

#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/srb/srb_model.h"

namespace caper::srb {

// Accelerations of the single rigid body: p̈, the COM acceleration in world coordinates (m/s²),
// and Ω̇, the angular acceleration in body coordinates (rad/s²).
template <typename T>
struct SrbAcceleration {
  Eigen::Matrix<T, 3, 1> linear;
  Eigen::Matrix<T, 3, 1> angular;
};

// Single-rigid-body dynamics, the paper's eqs. (1a)-(1b), for n_s >= 0 feet:
//   p̈ = Σ_s f_s / m + g                                      (1a)
//   I_b Ω̇ + Ω × I_b Ω = Rᵀ Σ_s (p_f,s - p) × f_s              (1b)
// with R the body-to-world rotation (Ṙ = R Ω̂, eq. (1c)), Ω the angular velocity in body
// coordinates, p the COM in world coordinates, f_s the force on the body at foot s and p_f,s the
// foot position, both in world coordinates. The paper prints (1a) with "- g" for g pointing up
// and (1b) as f_s × (p - p_f,s); both are the same as the forms here (g points down; a × b =
// -b × a), written as the usual lever arm × force.
//
// forces and foot_positions are 3 x n_s (one column per foot, any Eigen expression with 3 rows and
// scalar T). Nothing is allocated when T is double. Throws std::invalid_argument if the two do not
// have 3 rows and the same number of columns.
template <typename T, typename ModelScalar, typename ForcesDerived, typename FeetDerived>
SrbAcceleration<T> ComputeSrbAcceleration(const SrbModel<ModelScalar>& model,
                                          const Eigen::Matrix<T, 3, 3>& rotation,
                                          const Eigen::Matrix<T, 3, 1>& angular_velocity,
                                          const Eigen::Matrix<T, 3, 1>& com_position,
                                          const Eigen::MatrixBase<ForcesDerived>& forces,
                                          const Eigen::MatrixBase<FeetDerived>& foot_positions) {
  static_assert(std::is_same_v<typename ForcesDerived::Scalar, T>,
                "forces must have the scalar type of the state");
  static_assert(std::is_same_v<typename FeetDerived::Scalar, T>,
                "foot_positions must have the scalar type of the state");
  if (forces.rows() != 3 || foot_positions.rows() != 3 || forces.cols() != foot_positions.cols()) {
    throw std::invalid_argument(
        "ComputeSrbAcceleration: forces and foot_positions must both be 3 x n_s, got " +
        std::to_string(forces.rows()) + "x" + std::to_string(forces.cols()) + " and " +
        std::to_string(foot_positions.rows()) + "x" + std::to_string(foot_positions.cols()));
  }
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 total_force = Vector3::Zero();
  Vector3 world_torque = Vector3::Zero();  // about the COM
  for (Eigen::Index s = 0; s < forces.cols(); ++s) {
    const Vector3 force = forces.col(s);
    const Vector3 lever = foot_positions.col(s) - com_position;
    total_force += force;
    world_torque += lever.cross(force);
  }
  const Eigen::Matrix<T, 3, 3> inertia = model.inertia().template cast<T>();
  const Eigen::Matrix<T, 3, 3> inertia_inverse = model.inertia_inverse().template cast<T>();
  const T mass(model.mass());

  SrbAcceleration<T> result;
  result.linear = total_force / mass + model.gravity().template cast<T>();
  const Vector3 body_torque = rotation.transpose() * world_torque;
  const Vector3 gyroscopic = angular_velocity.cross(inertia * angular_velocity);
  result.angular = inertia_inverse * (body_torque - gyroscopic);
  return result;
}

}  // namespace caper::srb
