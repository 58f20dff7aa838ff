// The paper's eq. (3) exponential, ExpTaylor4, and its departure from SO(3).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "test/framework/math/random_unit.h"

namespace caper::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

using testing::RandomUnit;

TEST(ExpTaylor4Test, IsTheTruncatedPowerSeries) {
  std::mt19937 rng(1);
  for (double angle : {0.0, 1e-3, 0.1, 0.7, 2.0}) {
    const Vector3d w = angle * RandomUnit(rng);
    const Matrix3d A = Hat(w);
    // sum_{k=0}^{4} A^k / k! with explicit matrix powers.
    Matrix3d series = Matrix3d::Identity();
    Matrix3d power = Matrix3d::Identity();
    double factorial = 1.0;
    for (int k = 1; k <= 4; ++k) {
      power = power * A;
      factorial *= k;
      series += power / factorial;
    }
    EXPECT_NEAR((ExpTaylor4(w) - series).norm(), 0.0, 1e-14 * (1.0 + angle * angle * angle * angle))
        << angle;
  }
}

TEST(ExpTaylor4Test, DiffersFromExpByTheFifthOrderTerm) {
  // Exp - ExpTaylor4 = W^5/120 + O(theta^6) and |W^5|_2 = theta^5.
  const Vector3d axis = Vector3d(1.0, -2.0, 0.5).normalized();
  for (double angle : {1e-2, 2e-2, 4e-2}) {
    const Vector3d w = angle * axis;
    const Matrix3d difference = Exp(w) - ExpTaylor4(w);
    const Matrix3d W = Hat(w);
    const Matrix3d fifth = W * W * W * W * W / 120.0;
    EXPECT_NEAR((difference - fifth).norm() / fifth.norm(), 0.0, 0.05) << angle;
  }
}

TEST(ExpTaylor4Test, OrthogonalityErrorMatchesTheClosedForm) {
  // |T^T T - I|_2 = theta^6/72 (1 - theta^2/8) exactly; check at angles where the error is far
  // above round-off.
  std::mt19937 rng(2);
  for (double angle : {0.2, 0.3, 0.5, 1.0}) {
    const Matrix3d T = ExpTaylor4((angle * RandomUnit(rng)).eval());
    const double expected = std::pow(angle, 6) / 72.0 * (1.0 - angle * angle / 8.0);
    EXPECT_NEAR(OrthogonalityError(T) / expected, 1.0, 1e-9) << angle;
    // Frobenius norm: sqrt(2) times the spectral one (K^2 has two eigenvalues -1).
    const double frobenius = (T.transpose() * T - Matrix3d::Identity()).norm();
    EXPECT_NEAR(frobenius / expected, std::sqrt(2.0), 1e-8) << angle;
  }
}

TEST(ExpTaylor4Test, OrthogonalityErrorGrowsAsThetaToTheSixthOver72) {
  // Least-squares fit of log(error) = log(coefficient) + slope log(theta) over [1e-2, 1e-1].
  // At theta = 1e-2 the error is 1.4e-14, still ~100 times the round-off of T^T T - I.
  std::mt19937 rng(3);
  std::vector<double> x;
  std::vector<double> y;
  const int samples = 41;
  for (int k = 0; k < samples; ++k) {
    const double angle = std::pow(10.0, -2.0 + k / (samples - 1.0));
    const Matrix3d T = ExpTaylor4((angle * RandomUnit(rng)).eval());
    const double error = OrthogonalityError(T);
    ASSERT_GT(error, 0.0);
    x.push_back(std::log(angle));
    y.push_back(std::log(error));
  }
  double mean_x = 0.0;
  double mean_y = 0.0;
  for (int k = 0; k < samples; ++k) {
    mean_x += x[k] / samples;
    mean_y += y[k] / samples;
  }
  double sxy = 0.0;
  double sxx = 0.0;
  for (int k = 0; k < samples; ++k) {
    sxy += (x[k] - mean_x) * (y[k] - mean_y);
    sxx += (x[k] - mean_x) * (x[k] - mean_x);
  }
  const double slope = sxy / sxx;
  const double coefficient = std::exp(mean_y - slope * mean_x);
  EXPECT_NEAR(slope, 6.0, 0.05);
  // With the slope fixed at 6 the coefficient is the geometric mean of error / theta^6.
  double log_ratio = 0.0;
  for (int k = 0; k < samples; ++k) log_ratio += (y[k] - 6.0 * x[k]) / samples;
  EXPECT_NEAR(std::exp(log_ratio) * 72.0, 1.0, 0.02);
  // The free fit's coefficient as well (its slope and intercept are correlated, so this is the
  // stricter test of the two).
  EXPECT_NEAR(coefficient * 72.0, 1.0, 0.02);
}

}  // namespace
}  // namespace caper::math
