#include "framework/math/rotation_trajectory.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "framework/math/so3.h"

namespace caper::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const std::vector<double> kRotationBreaks = {0.0, 0.2, 0.25, 0.6, 1.0};

Matrix3d StartRotation() {
  return Eigen::AngleAxisd(0.8, Vector3d(1, -1, 2).normalized()).toRotationMatrix();
}

TEST(RotationTrajectoryTest, ReproducesAConstantAngularVelocityMotion) {
  // R(t) = R0 Exp(t omega) sampled at the knots is recovered exactly between them.
  const Vector3d omega(2.0, -1.0, 3.0);  // |omega| * 0.4 < pi on the longest segment
  std::vector<Matrix3d> knots;
  for (double t : kRotationBreaks) knots.push_back(StartRotation() * Exp((t * omega).eval()));
  const RotationTrajectory trajectory(kRotationBreaks, knots);
  for (double t : {0.0, 0.1, 0.2, 0.22, 0.5, 0.77, 1.0}) {
    const Matrix3d expected = StartRotation() * Exp((t * omega).eval());
    EXPECT_NEAR((trajectory.value(t) - expected).norm(), 0.0, 1e-14) << t;
    EXPECT_NEAR((trajectory.angular_velocity(t) - omega).norm(), 0.0, 1e-13) << t;
    EXPECT_NEAR((trajectory.world_angular_velocity(t) - expected * omega).norm(), 0.0, 1e-13) << t;
  }
}

TEST(RotationTrajectoryTest, AngularVelocityMatchesFiniteDifferences) {
  std::vector<Matrix3d> knots;
  for (std::size_t i = 0; i < kRotationBreaks.size(); ++i) {
    knots.push_back(Exp(Vector3d(0.5 * i, std::sin(1.0 * i), -0.3 * i * i)));
  }
  const RotationTrajectory trajectory(kRotationBreaks, knots);
  const double h = 1e-6;
  for (double t : {0.1, 0.23, 0.4, 0.9}) {
    const Matrix3d R = trajectory.value(t);
    const Matrix3d dR = (trajectory.value(t + h) - trajectory.value(t - h)) / (2 * h);
    EXPECT_NEAR((Vee((R.transpose() * dR).eval()) - trajectory.angular_velocity(t)).norm(), 0.0,
                1e-7)
        << t;
    EXPECT_NEAR((Vee((dR * R.transpose()).eval()) - trajectory.world_angular_velocity(t)).norm(),
                0.0, 1e-7)
        << t;
  }
  for (std::size_t i = 0; i < kRotationBreaks.size(); ++i) {
    EXPECT_NEAR((trajectory.value(kRotationBreaks[i]) - knots[i]).norm(), 0.0, 1e-14) << i;
  }
}

TEST(RotationTrajectoryTest, RotationVectorSegmentsMayTurnMoreThanPi) {
  // Two segments of a full turn each: every knot is R0, but the body turns 720 deg.
  const Matrix3d R0 = StartRotation();
  const std::vector<Vector3d> phis = {2 * std::numbers::pi * Vector3d::UnitX(),
                                      2 * std::numbers::pi * Vector3d::UnitX()};
  const RotationTrajectory trajectory =
      RotationTrajectory::FromRotationVectors({0.0, 0.5, 1.0}, R0, phis);
  for (const Matrix3d& knot : trajectory.rotations()) EXPECT_NEAR((knot - R0).norm(), 0.0, 1e-14);
  EXPECT_NEAR(RotationError(R0, trajectory.value(0.125)).norm(), std::numbers::pi / 2, 1e-13);
  EXPECT_NEAR(RotationError(R0, trajectory.value(0.25)).norm(), std::numbers::pi, 1e-12);
  // Integrate the angular velocity recovered from the rotations over [0, 1].
  const int steps = 2000;
  Vector3d turned = Vector3d::Zero();
  for (int k = 0; k < steps; ++k) {
    turned += RotationError(trajectory.value(static_cast<double>(k) / steps),
                            trajectory.value(static_cast<double>(k + 1) / steps));
  }
  EXPECT_NEAR(turned.x(), 4 * std::numbers::pi, 1e-10);
  EXPECT_NEAR((trajectory.angular_velocity(0.7) - 4 * std::numbers::pi * Vector3d::UnitX()).norm(),
              0.0, 1e-13);
}

TEST(RotationTrajectoryTest, ClampsOutsideTheRange) {
  std::vector<Matrix3d> knots(kRotationBreaks.size(), StartRotation());
  knots.back() = Matrix3d::Identity();
  const RotationTrajectory trajectory(kRotationBreaks, knots);
  EXPECT_NEAR((trajectory.value(-1.0) - knots.front()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((trajectory.value(2.0) - knots.back()).norm(), 0.0, 1e-15);
  EXPECT_EQ(trajectory.angular_velocity(-0.1), Vector3d::Zero());
  EXPECT_EQ(trajectory.angular_velocity(1.1), Vector3d::Zero());
  // At t_n: the last segment's angular velocity.
  EXPECT_NEAR((trajectory.angular_velocity(1.0) - RotationError(knots[3], knots[4]) / 0.4).norm(),
              0.0, 1e-14);
}

TEST(RotationTrajectoryTest, ProjectsNearlyOrthogonalKnots) {
  std::vector<Matrix3d> knots(kRotationBreaks.size(), StartRotation());
  knots[2] *= 1.0 + 1e-5;
  knots[3](0, 1) += 2e-5;
  const RotationTrajectory trajectory(kRotationBreaks, knots);
  for (const Matrix3d& knot : trajectory.rotations()) {
    EXPECT_NEAR(OrthogonalityError(knot), 0.0, 1e-14);
    EXPECT_NEAR((knot - StartRotation()).norm(), 0.0, 2e-5);
  }
}

void ExpectRotationInvalid(const std::vector<double>& breaks, const std::vector<Matrix3d>& knots,
                           const std::string& message) {
  try {
    RotationTrajectory trajectory(breaks, knots);
    FAIL() << "expected std::invalid_argument: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(error.what(), message);
  }
}

TEST(RotationTrajectoryTest, ConstructorsRejectBadInput) {
  const Matrix3d I = Matrix3d::Identity();
  ExpectRotationInvalid({0.0, 1.0}, {I},
                        "RotationTrajectory: there are 1 rotations but 2 breakpoints");
  ExpectRotationInvalid(
      {0.0, 1.0}, {I, 1.1 * I},
      "RotationTrajectory: rotation 1 is not a rotation (|R^T R - I|_2 = 0.21 > 0.001)");
  ExpectRotationInvalid({0.0, 1.0}, {-I, I},
                        "RotationTrajectory: rotation 0 has a negative determinant");
  Matrix3d nan_matrix = I;
  nan_matrix(2, 2) = std::nan("");
  ExpectRotationInvalid({0.0, 1.0}, {I, nan_matrix},
                        "RotationTrajectory: rotation 1 has a non-finite entry");
  ExpectRotationInvalid(
      {0.0, -1.0}, {I, I},
      "RotationTrajectory: breakpoints must be strictly increasing, but t[1] = -1 is not "
      "greater than t[0] = 0");
  try {
    RotationTrajectory::FromRotationVectors({0.0, 1.0, 2.0}, I, {Vector3d::UnitZ()});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "RotationTrajectory: there are 1 rotation vectors but 2 segments");
  }
  try {
    RotationTrajectory::FromRotationVectors({0.0, 1.0}, I, {Vector3d(0, NAN, 0)});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "RotationTrajectory: rotation vector 0 has a non-finite entry");
  }
}

}  // namespace
}  // namespace caper::math
