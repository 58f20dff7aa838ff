// The evaluation overloads that write into preallocated outputs must not touch the heap. malloc is
// interposed for this test executable (glibc forwards to __libc_malloc); operator new and Eigen's
// aligned allocator both end up here.
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "test/support/allocation_counter.h"

#include "framework/math/cubic_hermite_trajectory.h"
#include "framework/math/piecewise_linear_trajectory.h"
#include "framework/math/rotation_interpolation.h"
#include "framework/math/rotation_trajectory.h"
#include "framework/math/so3.h"

namespace caper::math {
namespace {

using test::AllocationCounter;

TEST(NoAllocationTest, CounterSeesAllocations) {
  long count = 0;
  {
    AllocationCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    count = counter.count();
  }
  EXPECT_GE(count, 1);
}

TEST(NoAllocationTest, TrajectoryEvaluationIntoOutputsDoesNotAllocate) {
  const std::vector<double> breaks = {0.0, 0.1, 0.3, 0.6, 1.0};
  const PiecewiseLinearTrajectory linear(breaks, Eigen::MatrixXd::Random(12, 5));
  const CubicHermiteTrajectory cubic(breaks, Eigen::MatrixXd::Random(12, 5),
                                     Eigen::MatrixXd::Random(12, 5));
  std::vector<Eigen::Matrix3d> knots;
  for (int i = 0; i < 5; ++i) knots.push_back(Exp(Eigen::Vector3d(0.3 * i, -0.1 * i, 0.2)));
  const RotationTrajectory rotation(breaks, knots);
  Eigen::VectorXd out(12);
  Eigen::Matrix3d R_sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d w_sum = Eigen::Vector3d::Zero();
  double sum = 0.0;
  AllocationCounter counter;
  for (double t = -0.1; t < 1.1; t += 0.013) {
    linear.value(t, out);
    sum += out.sum();
    linear.derivative(t, out);
    sum += out.sum();
    cubic.value(t, out);
    sum += out.sum();
    cubic.derivative(t, out);
    sum += out.sum();
    cubic.second_derivative(t, out);
    sum += out.sum();
    R_sum += rotation.value(t);
    w_sum += rotation.angular_velocity(t) + rotation.world_angular_velocity(t);
    const Eigen::Matrix3d R = rotation.value(t);
    w_sum += Log(R) + RotationError(knots[1], R);
    R_sum += ExpTaylor4(w_sum) + GeodesicInterpolation(knots[0], R, 0.3) + RightJacobian(w_sum);
  }
  const long count = counter.count();
  EXPECT_EQ(count, 0);
  EXPECT_TRUE(std::isfinite(sum + R_sum.sum() + w_sum.sum()));
}

}  // namespace
}  // namespace caper::math
