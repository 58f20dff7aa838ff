#include "framework/math/cubic_hermite_trajectory.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace caper::math {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const std::vector<double> kHermiteBreaks = {0.0, 0.1, 0.35, 0.4, 1.0, 1.7};

// p(t) = c0 + c1 t + c2 t^2 + c3 t^3, one row per coordinate.
struct Cubic {
  MatrixXd c = MatrixXd::Random(3, 4);
  VectorXd Value(double t) const {
    return c.col(0) + t * (c.col(1) + t * (c.col(2) + t * c.col(3)));
  }
  VectorXd Derivative(double t) const { return c.col(1) + t * (2 * c.col(2) + 3 * t * c.col(3)); }
  VectorXd Second(double t) const { return 2 * c.col(2) + 6 * t * c.col(3); }
};

CubicHermiteTrajectory Sample(const Cubic& p, const std::vector<double>& breaks) {
  MatrixXd values(3, breaks.size());
  MatrixXd derivatives(3, breaks.size());
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    values.col(i) = p.Value(breaks[i]);
    derivatives.col(i) = p.Derivative(breaks[i]);
  }
  return CubicHermiteTrajectory(breaks, values, derivatives);
}

TEST(CubicHermiteTrajectoryTest, ExactOnCubicDataWithExactDerivatives) {
  const Cubic p;
  for (const auto& breaks :
       {kHermiteBreaks, std::vector<double>{0.0, 0.34, 0.68, 1.02, 1.36, 1.7}}) {
    const CubicHermiteTrajectory trajectory = Sample(p, breaks);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> time(0.0, 1.7);
    for (int k = 0; k < 200; ++k) {
      const double t = time(rng);
      EXPECT_NEAR((trajectory.value(t) - p.Value(t)).norm(), 0.0, 1e-13) << t;
      EXPECT_NEAR((trajectory.derivative(t) - p.Derivative(t)).norm(), 0.0, 1e-12) << t;
      EXPECT_NEAR((trajectory.second_derivative(t) - p.Second(t)).norm(), 0.0, 1e-10) << t;
    }
    for (double t : breaks) {
      EXPECT_NEAR((trajectory.second_derivative(t) - p.Second(t)).norm(), 0.0, 1e-10) << t;
    }
  }
}

TEST(CubicHermiteTrajectoryTest, InterpolatesValuesAndDerivativesAtTheKnots) {
  const MatrixXd values = MatrixXd::Random(2, 6);
  const MatrixXd derivatives = MatrixXd::Random(2, 6);
  const CubicHermiteTrajectory trajectory(kHermiteBreaks, values, derivatives);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR((trajectory.value(kHermiteBreaks[i]) - values.col(i)).norm(), 0.0, 1e-15) << i;
    EXPECT_NEAR((trajectory.derivative(kHermiteBreaks[i]) - derivatives.col(i)).norm(), 0.0, 1e-13)
        << i;
  }
}

TEST(CubicHermiteTrajectoryTest, DerivativesMatchFiniteDifferences) {
  const CubicHermiteTrajectory trajectory(kHermiteBreaks, MatrixXd::Random(4, 6),
                                          MatrixXd::Random(4, 6));
  const double h = 1e-6;
  for (double t : {0.05, 0.2, 0.37, 0.9, 1.5}) {
    const VectorXd d1 = (trajectory.value(t + h) - trajectory.value(t - h)) / (2 * h);
    EXPECT_NEAR((trajectory.derivative(t) - d1).norm(), 0.0, 1e-7) << t;
    const VectorXd d2 = (trajectory.derivative(t + h) - trajectory.derivative(t - h)) / (2 * h);
    EXPECT_NEAR((trajectory.second_derivative(t) - d2).norm(), 0.0, 1e-5) << t;
  }
}

TEST(CubicHermiteTrajectoryTest, ClampsOutsideTheRangeAndFillsOutputs) {
  const MatrixXd values = MatrixXd::Random(2, 6);
  const CubicHermiteTrajectory trajectory(kHermiteBreaks, values, MatrixXd::Random(2, 6));
  EXPECT_EQ(trajectory.value(-1.0), VectorXd(values.col(0)));
  EXPECT_EQ(trajectory.value(3.0), VectorXd(values.col(5)));
  EXPECT_EQ(trajectory.derivative(-1.0), VectorXd::Zero(2));
  EXPECT_EQ(trajectory.second_derivative(3.0), VectorXd::Zero(2));
  VectorXd out(2);
  trajectory.value(0.5, out);
  EXPECT_EQ(out, trajectory.value(0.5));
  trajectory.derivative(0.5, out);
  EXPECT_EQ(out, trajectory.derivative(0.5));
  trajectory.second_derivative(0.5, out);
  EXPECT_EQ(out, trajectory.second_derivative(0.5));
  VectorXd wrong(3);
  EXPECT_THROW(trajectory.derivative(0.5, wrong), std::invalid_argument);
}

void ExpectHermiteInvalid(const std::vector<double>& breaks, const MatrixXd& values,
                          const MatrixXd& derivatives, const std::string& message) {
  try {
    CubicHermiteTrajectory trajectory(breaks, values, derivatives);
    FAIL() << "expected std::invalid_argument: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(error.what(), message);
  }
}

TEST(CubicHermiteTrajectoryTest, ConstructorRejectsBadInput) {
  ExpectHermiteInvalid({0.0, 1.0}, MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 2),
                       "CubicHermiteTrajectory: derivatives has 3 rows but values has 2");
  ExpectHermiteInvalid(
      {0.0, 1.0}, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 3),
      "CubicHermiteTrajectory: derivatives has 3 columns but there are 2 breakpoints");
  ExpectHermiteInvalid({0.0, 1.0, 2.0}, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 3),
                       "CubicHermiteTrajectory: values has 2 columns but there are 3 breakpoints");
  MatrixXd inf_derivatives = MatrixXd::Zero(2, 2);
  inf_derivatives(1, 0) = INFINITY;
  ExpectHermiteInvalid({0.0, 1.0}, MatrixXd::Zero(2, 2), inf_derivatives,
                       "CubicHermiteTrajectory: derivatives has a non-finite entry");
  ExpectHermiteInvalid(
      {1.0, 1.0}, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2),
      "CubicHermiteTrajectory: breakpoints must be strictly increasing, but t[1] = 1 is "
      "not greater than t[0] = 1");
}

}  // namespace
}  // namespace caper::math
