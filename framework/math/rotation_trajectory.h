#pragma once

#include <vector>

#include <Eigen/Core>

#include "framework/math/breakpoints.h"

namespace caper::math {

/// A rotation trajectory through knots R_0, ..., R_n (body to world) at breakpoints t_0 < ... <
/// t_n, with constant body angular velocity on each segment:
///   R(t) = R_i Exp(s phi_i),  s = (t - t_i) / (t_{i+1} - t_i),
/// omega_body(t) = phi_i / (t_{i+1} - t_i), omega_world(t) = R(t) omega_body(t).
/// With the knot constructor phi_i = Log(R_i^T R_{i+1}) (the geodesic, a turn of at most pi per
/// segment); FromRotationVectors takes the phi_i themselves, so a segment may turn by any angle.
///
/// Outside [t_0, t_n] the rotation is clamped (R_0 before, R_n after) and the angular velocity is
/// zero. At an interior breakpoint the angular velocity is that of the segment starting there; at
/// t_n that of the last segment. Evaluation returns fixed-size results and never allocates.
class RotationTrajectory {
 public:
  /// Knots need not be exactly orthogonal (optimizer output is not): each is replaced by its
  /// nearest rotation. Throws std::invalid_argument for bad breakpoints (see Breakpoints), for
  /// "RotationTrajectory: there are K rotations but N breakpoints",
  /// "RotationTrajectory: rotation k has a non-finite entry",
  /// "RotationTrajectory: rotation k is not a rotation (|R^T R - I|_2 = e > 0.001)" and
  /// "RotationTrajectory: rotation k has a negative determinant".
  RotationTrajectory(std::vector<double> breaks, const std::vector<Eigen::Matrix3d>& rotations);

  /// The trajectory starting at R0 whose segment i turns by the body-frame rotation vector
  /// phis[i] (any length): R_{i+1} = R_i Exp(phis[i]). Throws std::invalid_argument as the
  /// constructor does (for R0), and "RotationTrajectory: there are K rotation vectors but N
  /// segments", "RotationTrajectory: rotation vector i has a non-finite entry".
  static RotationTrajectory FromRotationVectors(std::vector<double> breaks,
                                                const Eigen::Matrix3d& R0,
                                                const std::vector<Eigen::Vector3d>& phis);

  double start_time() const { return breaks_.start_time(); }
  double end_time() const { return breaks_.end_time(); }
  const Breakpoints& breakpoints() const { return breaks_; }
  /// The knots (projected to rotations).
  const std::vector<Eigen::Matrix3d>& rotations() const { return rotations_; }
  /// The body-frame rotation vector of each segment.
  const std::vector<Eigen::Vector3d>& segment_rotation_vectors() const { return phis_; }

  /// R(t), body to world.
  Eigen::Matrix3d value(double t) const;
  /// The angular velocity in the body frame, R^T dR/dt = Hat(omega).
  Eigen::Vector3d angular_velocity(double t) const;
  /// The angular velocity in the world frame, dR/dt R^T = Hat(omega).
  Eigen::Vector3d world_angular_velocity(double t) const;

 private:
  RotationTrajectory(Breakpoints breaks, std::vector<Eigen::Matrix3d> rotations,
                     std::vector<Eigen::Vector3d> phis);

  Breakpoints breaks_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<Eigen::Vector3d> phis_;
};

}  // namespace caper::math
