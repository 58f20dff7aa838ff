// Forward-mode AutoDiff through the SO(3) functions, against central finite differences and
// against identities whose derivatives are known exactly.
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "framework/math/so3.h"
#include "test/framework/math/random_unit.h"

namespace caper::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Ad3 = Eigen::AutoDiffScalar<Eigen::Vector3d>;

using testing::RandomUnit;

// x as AutoDiff variables, derivative k = unit vector k of size n.
template <int Rows, int Cols>
Eigen::Matrix<Ad, Rows, Cols> Seed(const Eigen::Matrix<double, Rows, Cols>& x) {
  Eigen::Matrix<Ad, Rows, Cols> result;
  const int n = static_cast<int>(x.size());
  for (int k = 0; k < n; ++k) result(k) = Ad(x(k), n, k);
  return result;
}

// d output(i) / d input(k) from AutoDiff, as a matrix.
template <typename Derived>
Eigen::MatrixXd DerivativesOf(const Eigen::MatrixBase<Derived>& y, int n) {
  Eigen::MatrixXd J(y.size(), n);
  for (int i = 0; i < y.size(); ++i) {
    const auto& d = y(i).derivatives();
    J.row(i) = d.size() == 0 ? Eigen::RowVectorXd::Zero(n) : Eigen::RowVectorXd(d.transpose());
  }
  return J;
}

// Central differences of f: R^n -> R^m (columns of the flattened output).
Eigen::MatrixXd CentralDifference(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                  const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd y = f(x);
  Eigen::MatrixXd J(y.size(), x.size());
  for (int k = 0; k < x.size(); ++k) {
    Eigen::VectorXd plus = x;
    Eigen::VectorXd minus = x;
    plus(k) += h;
    minus(k) -= h;
    J.col(k) = (f(plus) - f(minus)) / (2 * h);
  }
  return J;
}

Eigen::VectorXd Flatten(const Matrix3d& M) {
  return Eigen::Map<const Eigen::VectorXd>(M.data(), 9);
}

TEST(So3AutoDiffTest, ExpDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(1);
  // Includes both sides of the series switch at theta = 1e-3, and 0 exactly.
  for (double angle :
       {0.0, 1e-9, 9.99e-4, 1.001e-3, 0.5, 2.0, std::numbers::pi - 1e-4, std::numbers::pi, 4.0}) {
    const Vector3d w = angle * RandomUnit(rng);
    const Eigen::MatrixXd ad = DerivativesOf(Exp(Seed(w)).reshaped(), 3);
    const auto f = [](const Eigen::VectorXd& x) { return Flatten(Exp(Vector3d(x))); };
    const Eigen::MatrixXd fd = CentralDifference(f, w, 1e-6);
    EXPECT_NEAR((ad - fd).norm(), 0.0, 1e-8) << angle;
  }
}

TEST(So3AutoDiffTest, ExpTaylor4DerivativesMatchFiniteDifferences) {
  const Vector3d w(0.3, -0.2, 0.1);
  const Eigen::MatrixXd ad = DerivativesOf(ExpTaylor4(Seed(w)).reshaped(), 3);
  const auto f = [](const Eigen::VectorXd& x) { return Flatten(ExpTaylor4(Vector3d(x))); };
  EXPECT_NEAR((ad - CentralDifference(f, w, 1e-6)).norm(), 0.0, 1e-8);
}

TEST(So3AutoDiffTest, LogDerivativesMatchFiniteDifferencesInAllNineEntries) {
  // Perturbing each entry of R leaves SO(3): this is what an optimizer sees.
  std::mt19937 rng(2);
  for (double angle : {0.0, 1e-9, 1e-4, 0.5, 2.0, 2.3, 2.4, 3.0, std::numbers::pi - 1e-3}) {
    const Matrix3d R = Eigen::AngleAxisd(angle, RandomUnit(rng)).toRotationMatrix();
    const Eigen::Matrix<Ad, 3, 3> R_ad = Seed(R);
    const Eigen::MatrixXd ad = DerivativesOf(Log(R_ad), 9);
    const auto f = [](const Eigen::VectorXd& x) {
      return Eigen::VectorXd(Log(Eigen::Map<const Matrix3d>(x.data())));
    };
    const Eigen::MatrixXd fd = CentralDifference(f, Flatten(R), 1e-7);
    EXPECT_NEAR((ad - fd).norm(), 0.0, 1e-6 * (1.0 + fd.norm())) << angle;
  }
}

TEST(So3AutoDiffTest, LogDerivativesAreFiniteAtExactlyPi) {
  // Log jumps between +axis and -axis at pi, so only finiteness is asked for here; the
  // derivative along the rotation's own axis is still exact: d|Log| / dtheta = 1.
  for (const Vector3d& axis :
       {Vector3d(Vector3d::UnitZ()), Vector3d(Vector3d(1, 2, 3).normalized())}) {
    const Matrix3d R = Eigen::AngleAxisd(std::numbers::pi, axis).toRotationMatrix();
    const Eigen::MatrixXd J = DerivativesOf(Log(Seed(R)), 9);
    EXPECT_TRUE(J.allFinite());
    Eigen::Matrix<Ad, 3, 1> w;
    for (int k = 0; k < 3; ++k) w(k) = Ad(std::numbers::pi * axis(k), 1, 0);
    // Seeded along d/dtheta: w = theta axis, derivative axis.
    for (int k = 0; k < 3; ++k) w(k).derivatives()(0) = axis(k);
    const Eigen::Matrix<Ad, 3, 1> back = Log(Exp(w));
    Vector3d d_back;
    for (int k = 0; k < 3; ++k) d_back(k) = back(k).derivatives()(0);
    EXPECT_TRUE(d_back.allFinite());
    // Whichever sign Log picks (theta axis, or -(2 pi - theta) axis), d/dtheta is +axis.
    EXPECT_NEAR((d_back - axis).norm(), 0.0, 1e-9);
  }
}

TEST(So3AutoDiffTest, LogOfExpHasTheIdentityDerivative) {
  // d/dw Log(Exp(w)) = I exactly for |w| < pi, through every branch of both functions.
  std::mt19937 rng(3);
  for (double angle :
       {0.0, 1e-12, 1e-6, 9.99e-4, 1.001e-3, 0.5, 2.3, 2.4, 3.0, std::numbers::pi - 1e-6}) {
    const Vector3d w = angle * RandomUnit(rng);
    const Eigen::MatrixXd J = DerivativesOf(Log(Exp(Seed(w))), 3);
    EXPECT_NEAR((J - Matrix3d::Identity()).norm(), 0.0, 1e-9 / (std::numbers::pi - angle)) << angle;
  }
}

TEST(So3AutoDiffTest, FixedSizeDerivativesWork) {
  const Vector3d w(0.4, 0.1, -0.9);
  Eigen::Matrix<Ad3, 3, 1> w_ad;
  for (int k = 0; k < 3; ++k) w_ad(k) = Ad3(w(k), Vector3d::Unit(k));
  const Eigen::Matrix<Ad3, 3, 1> back = Log(Exp(w_ad));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(back(i).value(), w(i), 1e-15);
    EXPECT_NEAR((back(i).derivatives() - Vector3d::Unit(i)).norm(), 0.0, 1e-14);
  }
}

TEST(So3AutoDiffTest, ExpDerivativeIsGivenByTheRightJacobian) {
  // dExp(w)/dw_k = Exp(w) Hat(Jr(w) e_k).
  std::mt19937 rng(4);
  for (double angle : {0.0, 5e-3, 0.5, 2.5}) {
    const Vector3d w = angle * RandomUnit(rng);
    const Eigen::Matrix<Ad, 3, 3> R = Exp(Seed(w));
    const Matrix3d Jr = RightJacobian(w);
    for (int k = 0; k < 3; ++k) {
      Matrix3d dR;
      for (int e = 0; e < 9; ++e) dR(e) = R(e).derivatives()(k);
      const Matrix3d expected = Exp(w) * Hat(Jr.col(k));
      EXPECT_NEAR((dR - expected).norm(), 0.0, 1e-14) << angle;
    }
  }
}

TEST(So3AutoDiffTest, RotationErrorWithDoubleReferenceMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  const Matrix3d R_ref = Eigen::AngleAxisd(1.0, RandomUnit(rng)).toRotationMatrix();
  for (double angle : {0.0, 0.3, 3.0}) {
    const Matrix3d R = R_ref * Exp((angle * RandomUnit(rng)).eval());
    const Eigen::Matrix<Ad, 3, 1> e = RotationError(R_ref, Seed(R));
    const Eigen::MatrixXd ad = DerivativesOf(e, 9);
    const auto f = [&R_ref](const Eigen::VectorXd& x) {
      return Eigen::VectorXd(RotationError(R_ref, Eigen::Map<const Matrix3d>(x.data())));
    };
    EXPECT_NEAR((ad - CentralDifference(f, Flatten(R), 1e-7)).norm(), 0.0, 1e-6) << angle;
    // The reference may be the AutoDiff argument as well.
    const Eigen::Matrix<Ad, 3, 1> e_ref = RotationError(Seed(R_ref), R);
    const auto f_ref = [&R](const Eigen::VectorXd& x) {
      return Eigen::VectorXd(RotationError(Eigen::Map<const Matrix3d>(x.data()), R));
    };
    EXPECT_NEAR((DerivativesOf(e_ref, 9) - CentralDifference(f_ref, Flatten(R_ref), 1e-7)).norm(),
                0.0, 1e-6)
        << angle;
  }
}

}  // namespace
}  // namespace caper::math
