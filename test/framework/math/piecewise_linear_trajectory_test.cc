#include "framework/math/piecewise_linear_trajectory.h"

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

const std::vector<double> kLinearBreaks = {-1.0, -0.2, 0.0, 0.7, 2.5};

TEST(PiecewiseLinearTrajectoryTest, ExactOnLinearData) {
  const VectorXd a = (VectorXd(3) << 1.0, -2.0, 0.5).finished();
  const VectorXd b = (VectorXd(3) << 0.3, 4.0, -1.5).finished();
  MatrixXd values(3, kLinearBreaks.size());
  for (std::size_t i = 0; i < kLinearBreaks.size(); ++i) values.col(i) = a + b * kLinearBreaks[i];
  const PiecewiseLinearTrajectory trajectory(kLinearBreaks, values);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> time(-1.0, 2.5);
  for (int k = 0; k < 100; ++k) {
    const double t = time(rng);
    EXPECT_NEAR((trajectory.value(t) - (a + b * t)).norm(), 0.0, 1e-14) << t;
    EXPECT_NEAR((trajectory.derivative(t) - b).norm(), 0.0, 1e-13) << t;
  }
}

TEST(PiecewiseLinearTrajectoryTest, PassesThroughTheKnotsWithOneSidedDerivatives) {
  MatrixXd values(2, 5);
  values << 0.0, 1.0, -1.0, 2.0, 2.0,  //
      5.0, 4.0, 3.0, 2.0, 1.0;
  const PiecewiseLinearTrajectory trajectory(kLinearBreaks, values);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(trajectory.value(kLinearBreaks[i]), VectorXd(values.col(i))) << i;
  }
  // Interior breakpoint t_2: the slope of the segment that starts there.
  EXPECT_NEAR((trajectory.derivative(0.0) - (values.col(3) - values.col(2)) / 0.7).norm(), 0.0,
              1e-14);
  // The end t_n: the slope of the last segment.
  EXPECT_NEAR((trajectory.derivative(2.5) - (values.col(4) - values.col(3)) / 1.8).norm(), 0.0,
              1e-14);
}

TEST(PiecewiseLinearTrajectoryTest, DerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  const MatrixXd values = MatrixXd::Random(4, 5);
  const PiecewiseLinearTrajectory trajectory(kLinearBreaks, values);
  const double h = 1e-6;
  for (double t : {-0.9, -0.1, 0.3, 1.2, 2.4}) {
    const VectorXd fd = (trajectory.value(t + h) - trajectory.value(t - h)) / (2 * h);
    EXPECT_NEAR((trajectory.derivative(t) - fd).norm(), 0.0, 1e-8) << t;
  }
}

TEST(PiecewiseLinearTrajectoryTest, ClampsOutsideTheRange) {
  const MatrixXd values = MatrixXd::Random(2, 5);
  const PiecewiseLinearTrajectory trajectory(kLinearBreaks, values);
  EXPECT_EQ(trajectory.start_time(), -1.0);
  EXPECT_EQ(trajectory.end_time(), 2.5);
  EXPECT_EQ(trajectory.value(-5.0), VectorXd(values.col(0)));
  EXPECT_EQ(trajectory.value(9.0), VectorXd(values.col(4)));
  EXPECT_EQ(trajectory.derivative(-1.0001), VectorXd::Zero(2));
  EXPECT_EQ(trajectory.derivative(2.5001), VectorXd::Zero(2));
}

TEST(PiecewiseLinearTrajectoryTest, OutputOverloadsMatchAndCheckTheSize) {
  const MatrixXd values = MatrixXd::Random(3, 5);
  const PiecewiseLinearTrajectory trajectory(kLinearBreaks, values);
  VectorXd out(3);
  trajectory.value(0.4, out);
  EXPECT_EQ(out, trajectory.value(0.4));
  trajectory.derivative(0.4, out);
  EXPECT_EQ(out, trajectory.derivative(0.4));
  // A segment of a larger vector works as an output too.
  VectorXd big = VectorXd::Zero(5);
  trajectory.value(0.4, big.segment(1, 3));
  EXPECT_EQ(VectorXd(big.segment(1, 3)), trajectory.value(0.4));
  VectorXd wrong(2);
  try {
    trajectory.value(0.4, wrong);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "PiecewiseLinearTrajectory: output has size 2 but the trajectory has 3 rows");
  }
}

void ExpectLinearInvalid(const std::vector<double>& breaks, const MatrixXd& values,
                         const std::string& message) {
  try {
    PiecewiseLinearTrajectory trajectory(breaks, values);
    FAIL() << "expected std::invalid_argument: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(error.what(), message);
  }
}

TEST(PiecewiseLinearTrajectoryTest, ConstructorRejectsBadInput) {
  ExpectLinearInvalid(
      {0.0, 1.0, 2.0}, MatrixXd::Zero(2, 2),
      "PiecewiseLinearTrajectory: values has 2 columns but there are 3 breakpoints");
  ExpectLinearInvalid({0.0, 1.0}, MatrixXd::Zero(0, 2),
                      "PiecewiseLinearTrajectory: values has no rows");
  MatrixXd nan_values = MatrixXd::Zero(1, 2);
  nan_values(0, 1) = std::nan("");
  ExpectLinearInvalid({0.0, 1.0}, nan_values,
                      "PiecewiseLinearTrajectory: values has a non-finite entry");
  ExpectLinearInvalid(
      {0.0, 2.0, 1.0}, MatrixXd::Zero(1, 3),
      "PiecewiseLinearTrajectory: breakpoints must be strictly increasing, but t[2] = 1 "
      "is not greater than t[1] = 2");
  ExpectLinearInvalid({0.0}, MatrixXd::Zero(1, 1),
                      "PiecewiseLinearTrajectory: need at least 2 breakpoints, got 1");
}

}  // namespace
}  // namespace caper::math
