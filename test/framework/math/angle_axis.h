#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace caper::math::testing {

/// The rotation by `angle` about `axis` (normalized here), by Eigen's AngleAxis: built
/// independently of the code under test.
inline Eigen::Matrix3d AngleAxis(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace caper::math::testing
