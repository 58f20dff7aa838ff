#include "framework/math/rotation_interpolation.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "test/framework/math/angle_axis.h"

namespace caper::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

using testing::AngleAxis;

TEST(RotationInterpolationTest, GeodesicHitsBothEndsAndSplitsTheAngle) {
  const Matrix3d R0 = AngleAxis(0.7, Vector3d(1, 2, 3));
  const Matrix3d R1 = AngleAxis(2.1, Vector3d(-1, 0, 2));
  EXPECT_NEAR((GeodesicInterpolation(R0, R1, 0.0) - R0).norm(), 0.0, 1e-15);
  EXPECT_NEAR((GeodesicInterpolation(R0, R1, 1.0) - R1).norm(), 0.0, 1e-14);
  const double total = RotationError(R0, R1).norm();
  for (double s : {0.1, 0.25, 0.5, 0.9}) {
    const Matrix3d R = GeodesicInterpolation(R0, R1, s);
    EXPECT_NEAR(RotationError(R0, R).norm(), s * total, 1e-14);
    EXPECT_NEAR(RotationError(R, R1).norm(), (1 - s) * total, 1e-14);
  }
}

TEST(RotationInterpolationTest, FourPiTurnIsNotTheIdentityPath) {
  const Matrix3d R0 = AngleAxis(0.4, Vector3d(0, 1, 1));
  const Vector3d phi = 4 * std::numbers::pi * Vector3d::UnitX();
  // At s = 0.5 the body has turned 360 deg: the same rotation as at the start and the end.
  EXPECT_NEAR((RotationVectorInterpolation(R0, phi, 0.5) - R0).norm(), 0.0, 1e-14);
  EXPECT_NEAR((RotationVectorInterpolation(R0, phi, 1.0) - R0).norm(), 0.0, 1e-14);
  // ... but not in between: a half turn at s = 1/4 and s = 3/4, a quarter turn at s = 1/8.
  for (double s : {0.25, 0.75}) {
    EXPECT_NEAR(RotationError(R0, RotationVectorInterpolation(R0, phi, s)).norm(), std::numbers::pi,
                1e-12);
  }
  EXPECT_NEAR(RotationError(R0, RotationVectorInterpolation(R0, phi, 0.125)).norm(),
              std::numbers::pi / 2, 1e-14);
  // Integrate the body angular velocity recovered from the rotations themselves: the relative
  // rotation over each small step, Log(R_k^T R_k+1), sums to the whole turn.
  const int steps = 1000;
  Vector3d turned = Vector3d::Zero();
  for (int k = 0; k < steps; ++k) {
    const Matrix3d Ra = RotationVectorInterpolation(R0, phi, static_cast<double>(k) / steps);
    const Matrix3d Rb = RotationVectorInterpolation(R0, phi, static_cast<double>(k + 1) / steps);
    turned += RotationError(Ra, Rb);
  }
  EXPECT_NEAR(turned.x(), 4 * std::numbers::pi, 1e-11);
  EXPECT_NEAR(turned.tail<2>().norm(), 0.0, 1e-11);
  // The closed form agrees with the integral: phi / duration over a duration of 1.
  EXPECT_NEAR((RotationVectorBodyAngularVelocity(phi, 1.0) - turned).norm(), 0.0, 1e-11);
}

TEST(RotationInterpolationTest, AngularVelocitiesMatchFiniteDifferences) {
  const Matrix3d R0 = AngleAxis(1.1, Vector3d(3, -1, 2));
  const Vector3d phi(5.0, -2.0, 7.0);  // longer than pi
  const double duration = 0.8;
  const Vector3d body = RotationVectorBodyAngularVelocity(phi, duration);
  const Vector3d world = RotationVectorWorldAngularVelocity(R0, phi, duration);
  const double h = 1e-6;
  for (double t : {0.1, 0.4, 0.75}) {
    const Matrix3d R = RotationVectorInterpolation(R0, phi, t / duration);
    const Matrix3d dR = (RotationVectorInterpolation(R0, phi, (t + h) / duration) -
                         RotationVectorInterpolation(R0, phi, (t - h) / duration)) /
                        (2 * h);
    EXPECT_NEAR((Vee((R.transpose() * dR).eval()) - body).norm(), 0.0, 1e-7);
    EXPECT_NEAR((Vee((dR * R.transpose()).eval()) - world).norm(), 0.0, 1e-7);
  }
}

TEST(RotationInterpolationTest, WorksWithAutoDiffInTheParameter) {
  using Ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const Matrix3d R0 = AngleAxis(0.3, Vector3d(1, 0, 1));
  const Matrix3d R1 = AngleAxis(1.9, Vector3d(0, 1, -1));
  const Ad s(0.3, 1, 0);
  const Eigen::Matrix<Ad, 3, 3> R =
      GeodesicInterpolation(R0.cast<Ad>().eval(), R1.cast<Ad>().eval(), s);
  Matrix3d value;
  Matrix3d dR_ds;
  for (int k = 0; k < 9; ++k) {
    value(k) = R(k).value();
    dR_ds(k) = R(k).derivatives()(0);
  }
  // dR/ds = R Hat(Log(R0^T R1)).
  EXPECT_NEAR((dR_ds - value * Hat(RotationError(R0, R1))).norm(), 0.0, 1e-14);
}

TEST(RotationInterpolationTest, NonPositiveDurationThrows) {
  try {
    RotationVectorBodyAngularVelocity(Vector3d::UnitZ(), 0.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "RotationVectorBodyAngularVelocity: duration must be positive, got 0.000000");
  }
  EXPECT_THROW(RotationVectorWorldAngularVelocity(Matrix3d::Identity(), Vector3d::UnitZ(), -1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace caper::math
