// The touchdown-velocity term ε_v |v_xy(T)|² of the SRB cost: its value and gradient by closed
// form, and its effect on a solve: the lateral jump down (half its knots) lands slower sideways
// with it than without, by a longer flight, and still reaches its target.

#include <cmath>

#include <gtest/gtest.h>

#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "optimization/srb_timing/srb_cost_functions.h"

namespace caper::opt {
namespace {

TEST(HorizontalSquaredNormCost, WeighsOnlyTheHorizontalPart) {
  const HorizontalSquaredNormCost cost{0.5};
  Eigen::Matrix<double, 1, 1> y;
  cost(Eigen::Vector3d(1.2, -0.5, -3.0), y);
  EXPECT_DOUBLE_EQ(y[0], 0.5 * (1.44 + 0.25));
}

TEST(TouchdownVelocityCost, SlowsTheSidewaysTouchdownOfTheLateralJumpDown) {
  JumpTask task = LoadTask("lateral_jump_down");
  SrbTimingOptions options;
  options.knot_scale = 0.5;
  task.srb_weights.touchdown_velocity = 0.0;  // eq. (2) alone
  const SrbPlan free = SolveSrbTiming(task, options);
  task.srb_weights.touchdown_velocity = 0.5;
  const SrbPlan weighed = SolveSrbTiming(task, options);
  ASSERT_TRUE(free.ok()) << free.report.backend_status;
  ASSERT_TRUE(weighed.ok()) << weighed.report.backend_status;
  const int n = free.knots.num_intervals(), m = weighed.knots.num_intervals();
  const double v_free = free.knots.velocity.col(n).head<2>().norm();
  const double v_weighed = weighed.knots.velocity.col(m).head<2>().norm();
  EXPECT_LT(v_weighed, 0.85 * v_free) << v_free << " -> " << v_weighed << " m/s";
  EXPECT_GT(weighed.durations.back(), free.durations.back());  // a longer flight
  EXPECT_LT((weighed.knots.position.col(m) - task.target_position).norm(), 1e-6);
}

}  // namespace
}  // namespace caper::opt
