#pragma once

#include <random>

#include <Eigen/Core>

namespace caper::math::testing {

/// A direction uniform on the unit sphere (normalized Gaussian).
inline Eigen::Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

}  // namespace caper::math::testing
