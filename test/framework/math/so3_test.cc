#include "framework/math/so3.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "framework/math/smoothstep.h"
#include "test/framework/math/angle_axis.h"
#include "test/framework/math/random_unit.h"

namespace caper::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

using testing::AngleAxis;
using testing::RandomUnit;

// Angles over the whole range, including the branch points of Exp (1e-3), of Log (tan = 1e-3 and
// ~134 deg) and the ends 0 and pi.
std::vector<double> TestAngles() {
  return {1e-12,
          1e-9,
          1e-6,
          9.99e-4,
          1.001e-3,
          1e-2,
          0.1,
          0.5,
          1.0,
          2.0,
          2.33,
          2.35,
          2.5,
          3.0,
          std::numbers::pi - 1e-3,
          std::numbers::pi - 1e-6,
          std::numbers::pi - 1e-9};
}

TEST(So3Test, HatIsTheCrossProductAndVeeInvertsIt) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d w(uniform(rng), uniform(rng), uniform(rng));
    const Vector3d x(uniform(rng), uniform(rng), uniform(rng));
    const Matrix3d W = Hat(w);
    EXPECT_TRUE((W + W.transpose()).isZero(0.0));
    EXPECT_NEAR((W * x - w.cross(x)).norm(), 0.0, 1e-14);
    EXPECT_EQ(Vee(W), w);
    // Vee reads the skew part of any matrix.
    const Matrix3d M = Matrix3d::Random();
    EXPECT_NEAR((Hat(Vee(M)) - (M - M.transpose()) / 2).norm(), 0.0, 1e-15);
  }
}

TEST(So3Test, ExpIsARotationAndMatchesAngleAxis) {
  std::mt19937 rng(2);
  for (double angle :
       {0.0, 1e-12, 1e-7, 9.99e-4, 1.001e-3, 0.3, 1.0, 3.0, std::numbers::pi, 5.0, 12.0}) {
    const Vector3d axis = RandomUnit(rng);
    const Matrix3d R = Exp((angle * axis).eval());
    EXPECT_NEAR((R.transpose() * R - Matrix3d::Identity()).norm(), 0.0, 1e-14) << angle;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << angle;
    EXPECT_NEAR((R - AngleAxis(angle, axis)).norm(), 0.0, 1e-14) << angle;
  }
}

TEST(So3Test, ExpLogRoundTripOverAllAngles) {
  std::mt19937 rng(3);
  for (double angle : TestAngles()) {
    for (int trial = 0; trial < 10; ++trial) {
      const Vector3d axis = RandomUnit(rng);
      const Matrix3d R = AngleAxis(angle, axis);
      const Vector3d w = Log(R);
      ASSERT_TRUE(w.allFinite()) << angle;
      EXPECT_NEAR((Exp(w) - R).norm(), 0.0, 1e-14) << angle;
      // Near pi the rotation R fixes the vector only up to round-off times 1/sin(theta).
      const double tol = angle > 3.0 ? 1e-14 / std::sin(angle) + 1e-14 : 1e-14;
      EXPECT_NEAR((w - angle * axis).norm(), 0.0, tol) << angle;
    }
  }
}

TEST(So3Test, LogExpRoundTripBelowPi) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle_dist(0.0, std::numbers::pi - 1e-6);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d w = angle_dist(rng) * RandomUnit(rng);
    EXPECT_NEAR((Log(Exp(w)) - w).norm(), 0.0, 1e-12) << w.transpose();
  }
}

TEST(So3Test, LogAtIdentityAndExactlyPi) {
  EXPECT_EQ(Log(Matrix3d::Identity()), Vector3d::Zero());
  std::mt19937 rng(5);
  const std::vector<Vector3d> axes = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(),
                                      RandomUnit(rng), RandomUnit(rng)};
  for (const Vector3d& axis : axes) {
    const Matrix3d R = AngleAxis(std::numbers::pi, axis);
    const Vector3d w = Log(R);
    ASSERT_TRUE(w.allFinite());
    EXPECT_NEAR(w.norm(), std::numbers::pi, 1e-14);
    // Either sign of the axis is a correct answer at pi.
    EXPECT_NEAR(std::abs(w.normalized().dot(axis)), 1.0, 1e-14);
    EXPECT_NEAR((Exp(w) - R).norm(), 0.0, 1e-14);
  }
  // The exact matrix diag(1, -1, -1) (rotation by pi about x).
  const Vector3d w = Log(Vector3d(1, -1, -1).asDiagonal().toDenseMatrix());
  EXPECT_NEAR(std::abs(w.x()), std::numbers::pi, 1e-15);
  EXPECT_EQ(w.y(), 0.0);
  EXPECT_EQ(w.z(), 0.0);
}

TEST(So3Test, LogOfANearlyOrthogonalMatrixKeepsTheAngle) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> noise(-1e-6, 1e-6);
  for (double angle :
       {0.0, 1e-9, 1e-4, 0.5, 2.0, 2.34, 3.0, std::numbers::pi - 1e-6, std::numbers::pi}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Vector3d axis = RandomUnit(rng);
      Matrix3d R = AngleAxis(angle, axis);
      for (int k = 0; k < 9; ++k) R(k) += noise(rng);
      const Vector3d w = Log(R);
      ASSERT_TRUE(w.allFinite()) << angle;
      EXPECT_NEAR(w.norm(), angle, 1e-5) << angle;
    }
  }
  // A uniformly scaled rotation (cosine of the trace beyond [-1, 1]): no NaN.
  for (double scale : {1.001, 0.999}) {
    EXPECT_TRUE(Log((scale * Matrix3d::Identity()).eval()).allFinite());
    const Vector3d w = Log((scale * AngleAxis(std::numbers::pi, Vector3d::UnitZ())).eval());
    ASSERT_TRUE(w.allFinite());
    EXPECT_NEAR(w.norm(), std::numbers::pi, 1e-12);
  }
}

TEST(So3Test, LogIsFiniteFarFromAnyRotation) {
  EXPECT_TRUE(Log(Matrix3d::Zero().eval()).allFinite());
  EXPECT_TRUE(Log(Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()).allFinite());
  EXPECT_TRUE(Log((-Matrix3d::Identity()).eval()).allFinite());
}

TEST(So3Test, RotationErrorIsTheRelativeRotationVector) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix3d R_ref = AngleAxis(2.5, RandomUnit(rng));
    const Vector3d e = 1.3 * RandomUnit(rng);
    EXPECT_NEAR((RotationError(R_ref, (R_ref * Exp(e)).eval()) - e).norm(), 0.0, 1e-13);
    EXPECT_NEAR(RotationError(R_ref, R_ref).norm(), 0.0, 1e-15);
  }
}

TEST(So3Test, AcceptsEigenExpressions) {
  const Matrix3d A = AngleAxis(0.9, Vector3d(1, 2, 2));
  const Matrix3d B = AngleAxis(-0.4, Vector3d(0, 1, 3));
  const Matrix3d relative = A.transpose() * B;
  EXPECT_EQ(Log(A.transpose() * B), Log(relative));
  EXPECT_EQ(Vee(A.transpose() * B), Vee(relative));
  Eigen::Matrix<double, 6, 1> x;
  x << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  EXPECT_EQ(Exp(x.tail<3>()), Exp(Vector3d(0.4, 0.5, 0.6)));
  EXPECT_EQ(Hat(2.0 * x.head<3>()), Hat(Vector3d(0.2, 0.4, 0.6)));
}

TEST(So3Test, RightJacobianLinearizesExpToSecondOrder) {
  std::mt19937 rng(8);
  for (double angle : {0.0, 1e-5, 9.9e-3, 1.01e-2, 0.7, 2.0, 3.0}) {
    const Vector3d w = angle * RandomUnit(rng);
    const Matrix3d Jr = RightJacobian(w);
    const Vector3d direction = RandomUnit(rng);
    double previous_error = 0.0;
    for (double h : {1e-2, 5e-3, 2.5e-3}) {
      const Vector3d delta = h * direction;
      // Exp(w + delta) = Exp(w) Exp(Jr delta + O(h^2)).
      const double error =
          (Log((Exp(w).transpose() * Exp((w + delta).eval())).eval()) - Jr * delta).norm();
      EXPECT_LT(error, 2.0 * h * h) << angle;
      if (previous_error > 1e-12) {
        EXPECT_NEAR(previous_error / error, 4.0, 0.4) << angle << " " << h;
      }
      previous_error = error;
    }
  }
}

TEST(So3Test, RightJacobianInverseInvertsIt) {
  std::mt19937 rng(9);
  for (double angle : {0.0, 1e-7, 9.9e-3, 1.01e-2, 0.5, 2.0, std::numbers::pi, 5.0}) {
    const Vector3d w = angle * RandomUnit(rng);
    EXPECT_NEAR((RightJacobianInverse(w) * RightJacobian(w) - Matrix3d::Identity()).norm(), 0.0,
                1e-13)
        << angle;
  }
  // Jr(w) w = w: the axis is left alone.
  const Vector3d w(0.3, -1.0, 0.4);
  EXPECT_NEAR((RightJacobian(w) * w - w).norm(), 0.0, 1e-15);
}

TEST(So3Test, ProjectToRotationFindsTheNearestRotation) {
  std::mt19937 rng(10);
  const Matrix3d R = AngleAxis(1.2, RandomUnit(rng));
  EXPECT_NEAR((ProjectToRotation(R) - R).norm(), 0.0, 1e-14);
  // A symmetric positive stretch of R (polar decomposition R P) projects back to R.
  Matrix3d P = Matrix3d::Identity();
  P(0, 1) = P(1, 0) = 1e-3;
  P(2, 2) = 1.01;
  EXPECT_NEAR((ProjectToRotation((R * P).eval()) - R).norm(), 0.0, 1e-13);
  // A reflection projects to a proper rotation.
  const Matrix3d reflected = R * Vector3d(1.0, 1.0, -0.5).asDiagonal();
  const Matrix3d Q = ProjectToRotation(reflected);
  EXPECT_NEAR(Q.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(OrthogonalityError(Q), 0.0, 1e-14);
  Matrix3d bad = R;
  bad(1, 2) = std::nan("");
  try {
    ProjectToRotation(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "ProjectToRotation: M has a non-finite entry");
  }
}

TEST(So3Test, OrthogonalityErrorIsTheSpectralNorm) {
  const Matrix3d R = AngleAxis(0.4, Vector3d(1, 2, 3).normalized());
  EXPECT_NEAR(OrthogonalityError(R), 0.0, 1e-15);
  EXPECT_NEAR(OrthogonalityError((1.1 * R).eval()), 0.21, 1e-14);
  EXPECT_NEAR(OrthogonalityError((R * Vector3d(1.0, 0.5, 1.2).asDiagonal()).eval()), 0.75, 1e-14);
}

TEST(So3Test, QuaternionsMatchEigen) {
  std::mt19937 rng(11);
  for (double angle : {0.0, 1e-8, 0.5, 2.0, 3.0, std::numbers::pi - 1e-9, std::numbers::pi}) {
    for (const Vector3d& axis : {Vector3d(Vector3d::UnitX()), Vector3d(Vector3d::UnitY()),
                                 Vector3d(Vector3d::UnitZ()), RandomUnit(rng)}) {
      const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
      const Eigen::Vector4d xyzw = q.coeffs();  // Eigen stores (x, y, z, w) as well.
      EXPECT_NEAR((QuaternionToRotation(xyzw) - q.toRotationMatrix()).norm(), 0.0, 1e-14);
      EXPECT_NEAR((QuaternionToRotation((3.0 * xyzw).eval()) - q.toRotationMatrix()).norm(), 0.0,
                  1e-14);
      const Eigen::Vector4d back = RotationToQuaternion(q.toRotationMatrix());
      EXPECT_GE(back(3), 0.0);
      // q and -q are the same rotation; compare up to sign.
      EXPECT_NEAR(std::abs(back.dot(xyzw)), 1.0, 1e-14) << angle;
    }
  }
}

TEST(So3Test, HeadingAndTiltOfRotationsAboutTheAxes) {
  for (const double a : {-3.0, -1.2, 0.0, 0.4, 2.9}) {
    // A yaw of a is heading a with no tilt; a roll or pitch of a tilts by |a| (heading 0 or π).
    EXPECT_NEAR(Heading(Exp(Vector3d(0.0, 0.0, a))), a, 1e-12) << a;
    EXPECT_NEAR(Tilt(Exp(Vector3d(0.0, 0.0, a))), 0.0, 1e-7) << a;
    EXPECT_NEAR(Tilt(Exp(Vector3d(a, 0.0, 0.0))), std::abs(a), 1e-7) << a;
    EXPECT_NEAR(Tilt(Exp(Vector3d(0.0, a, 0.0))), std::abs(a), 1e-7) << a;
    // Heading after a roll keeps the body x axis: unchanged by any roll.
    EXPECT_NEAR(Heading(Exp(Vector3d(0.0, 0.0, a)) * Exp(Vector3d(0.7, 0.0, 0.0))), a, 1e-12);
  }
}

TEST(SmoothstepTest, RisesFromZeroToOneWithFlatEnds) {
  EXPECT_EQ(Smoothstep(-1.0), 0.0);
  EXPECT_EQ(Smoothstep(0.0), 0.0);
  EXPECT_EQ(Smoothstep(0.5), 0.5);
  EXPECT_EQ(Smoothstep(1.0), 1.0);
  EXPECT_EQ(Smoothstep(2.0), 1.0);
  const double h = 1e-6;  // slope 0 at the ends, 1.5 in the middle
  EXPECT_NEAR(Smoothstep(h) / h, 0.0, 1e-5);
  EXPECT_NEAR((1.0 - Smoothstep(1.0 - h)) / h, 0.0, 1e-5);
  EXPECT_NEAR((Smoothstep(0.5 + h) - Smoothstep(0.5 - h)) / (2 * h), 1.5, 1e-6);
}

}  // namespace
}  // namespace caper::math
