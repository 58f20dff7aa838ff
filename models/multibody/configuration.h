#pragma once

// Operations on the configuration manifold (double precision).
//
// q has nq entries; a free joint's block is [p (world); unit quaternion (x, y, z, w)], tangent
// [linear; angular] velocity in the base frame. Integrate uses the SE(3) exponential on the free
// joint (as Pinocchio's free-flyer): the base moves along the screw of constant body-frame twist
// v dt, i.e. M1 = M0 * Exp(v dt). Difference is its inverse: Difference(q0, Integrate(q0, v, 1)) =
// v (for rotations below pi). 1-dof joints are Euclidean: q1 = q0 + v dt, Difference = q1 - q0. No
// Euler angles anywhere, so no singularity.
//
// Wrong vector sizes throw std::invalid_argument naming the argument.

#include <random>

#include <Eigen/Core>

#include "models/multibody/model.h"

namespace caper::multibody {

/// The neutral configuration: base at the origin, identity orientation, joints at 0 (clamped into
/// their limits when 0 is outside them).
Eigen::VectorXd Neutral(const Model& model);

/// q ⊕ (v dt).
Eigen::VectorXd Integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          double dt = 1.0);

/// The tangent vector v with Integrate(q0, v, 1) = q1.
Eigen::VectorXd Difference(const Model& model, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& q1);

/// A random configuration: joints uniform within their limits (within [-pi, pi] where unlimited),
/// base position uniform in [-1, 1]^3, orientation uniform on SO(3).
Eigen::VectorXd RandomConfiguration(const Model& model, std::mt19937& rng);

/// The quaternion blocks of q normalized in place.
void NormalizeConfiguration(const Model& model, Eigen::VectorXd& q);

/// SE(3) exponential and logarithm of a twist [linear; angular] (local helpers exposed for tests).
void Se3Exp(const Eigen::Matrix<double, 6, 1>& twist, Eigen::Matrix3d& rotation,
            Eigen::Vector3d& translation);
Eigen::Matrix<double, 6, 1> Se3Log(const Eigen::Matrix3d& rotation,
                                   const Eigen::Vector3d& translation);

}  // namespace caper::multibody
