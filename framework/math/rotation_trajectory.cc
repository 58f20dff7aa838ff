#include "framework/math/rotation_trajectory.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "framework/math/so3.h"

namespace caper::math {
namespace {

constexpr const char* kRotationTrajectoryName = "RotationTrajectory";
// Largest |R^T R - I|_2 accepted for a knot before it is projected onto SO(3).
constexpr double kOrthogonalityTolerance = 1e-3;

std::string Prefix() { return std::string(kRotationTrajectoryName) + ": "; }

Eigen::Matrix3d CheckedRotation(const Eigen::Matrix3d& R, std::size_t k) {
  if (!R.allFinite()) {
    throw std::invalid_argument(Prefix() + "rotation " + std::to_string(k) +
                                " has a non-finite entry");
  }
  const double error = OrthogonalityError(R);
  if (error > kOrthogonalityTolerance) {
    std::ostringstream message;
    message << Prefix() << "rotation " << k << " is not a rotation (|R^T R - I|_2 = " << error
            << " > " << kOrthogonalityTolerance << ")";
    throw std::invalid_argument(message.str());
  }
  if (R.determinant() < 0.0) {
    throw std::invalid_argument(Prefix() + "rotation " + std::to_string(k) +
                                " has a negative determinant");
  }
  return ProjectToRotation(R);
}

}  // namespace

RotationTrajectory::RotationTrajectory(Breakpoints breaks, std::vector<Eigen::Matrix3d> rotations,
                                       std::vector<Eigen::Vector3d> phis)
    : breaks_(std::move(breaks)), rotations_(std::move(rotations)), phis_(std::move(phis)) {}

RotationTrajectory::RotationTrajectory(std::vector<double> breaks,
                                       const std::vector<Eigen::Matrix3d>& rotations)
    : breaks_(std::move(breaks), kRotationTrajectoryName) {
  if (static_cast<int>(rotations.size()) != breaks_.size()) {
    throw std::invalid_argument(Prefix() + "there are " + std::to_string(rotations.size()) +
                                " rotations but " + std::to_string(breaks_.size()) +
                                " breakpoints");
  }
  rotations_.reserve(rotations.size());
  for (std::size_t k = 0; k < rotations.size(); ++k) {
    rotations_.push_back(CheckedRotation(rotations[k], k));
  }
  phis_.reserve(rotations.size() - 1);
  for (std::size_t i = 0; i + 1 < rotations_.size(); ++i) {
    phis_.push_back(RotationError(rotations_[i], rotations_[i + 1]));
  }
}

RotationTrajectory RotationTrajectory::FromRotationVectors(
    std::vector<double> breaks, const Eigen::Matrix3d& R0,
    const std::vector<Eigen::Vector3d>& phis) {
  Breakpoints grid(std::move(breaks), kRotationTrajectoryName);
  if (static_cast<int>(phis.size()) != grid.num_segments()) {
    throw std::invalid_argument(Prefix() + "there are " + std::to_string(phis.size()) +
                                " rotation vectors but " + std::to_string(grid.num_segments()) +
                                " segments");
  }
  std::vector<Eigen::Matrix3d> rotations;
  rotations.reserve(phis.size() + 1);
  rotations.push_back(CheckedRotation(R0, 0));
  for (std::size_t i = 0; i < phis.size(); ++i) {
    if (!phis[i].allFinite()) {
      throw std::invalid_argument(Prefix() + "rotation vector " + std::to_string(i) +
                                  " has a non-finite entry");
    }
    // Re-projecting keeps round-off from accumulating over many segments.
    rotations.push_back(ProjectToRotation(rotations.back() * Exp(phis[i])));
  }
  return RotationTrajectory(std::move(grid), std::move(rotations), phis);
}

Eigen::Matrix3d RotationTrajectory::value(double t) const {
  const double clamped = breaks_.Clamp(t);
  const int i = breaks_.SegmentIndex(clamped);
  const double s = (clamped - breaks_.time(i)) / breaks_.duration(i);
  const Eigen::Vector3d step = s * phis_[i];
  return rotations_[i] * Exp(step);
}

Eigen::Vector3d RotationTrajectory::angular_velocity(double t) const {
  if (t < start_time() || t > end_time()) return Eigen::Vector3d::Zero();
  const int i = breaks_.SegmentIndex(t);
  return phis_[i] / breaks_.duration(i);
}

Eigen::Vector3d RotationTrajectory::world_angular_velocity(double t) const {
  return value(t) * angular_velocity(t);
}

}  // namespace caper::math
