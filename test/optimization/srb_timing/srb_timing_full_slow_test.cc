// Every shipped task at full size: solves, satisfies its constraints, re-integrates, and the
// double flips really turn twice. Tens of seconds in all (the re-integration by RK4 at 1e-4 s is
// most of it), so these are slow tests: `scripts/test --all` or `ctest -L slow` runs them;
// shipped_tasks_test.cc solves the same tasks at half the knots in the default run.

#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/a1/a1_srb_model.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "test/optimization/srb_timing/srb_test_tasks.h"

namespace caper::opt {
namespace {

class ShippedTaskTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedTaskTest, SolvesSatisfiesItsConstraintsAndReintegrates) {
  const JumpTask task = LoadTask(GetParam());
  const SrbPlan plan = SolveSrbTiming(task);
  std::cout << task.name << ": " << plan.report.backend_status << ", " << plan.report.iterations
            << " iterations, " << plan.report.solve_time_s << " s\n";
  ASSERT_TRUE(plan.ok()) << plan.report.backend_status;
  EXPECT_LE(plan.report.max_constraint_violation, 1e-6);
  EXPECT_TRUE(plan.report.so3_ok);
  for (const Eigen::Matrix3d& R : plan.knots.rotation) {
    EXPECT_LE(math::OrthogonalityError(R),
              task.taylor_exponential ? plan.report.so3_error_bound : 1e-6);
  }
  EXPECT_LT((plan.position.rightCols<1>() - task.target_position).norm(), 1e-6);
  const int n = plan.knots.num_intervals();
  const srb::SrbState end = testing::Reintegrate(plan.knots, a1::MakeA1SrbModel());
  EXPECT_LT((end.position - plan.knots.position.col(n)).norm(), 0.02);
  const double angle = math::RotationError(plan.knots.rotation[n], end.rotation).norm();
  EXPECT_LT(angle, 2.0 * std::numbers::pi / 180.0);
  // The rotation actually performed is the task's unwrapped rotation vector (5 %).
  const Eigen::Vector3d phi = task.target_rotation_vector;
  if (phi.norm() > std::numbers::pi) {
    const Eigen::Vector3d turned = testing::IntegratedAngularVelocity(plan.knots);
    EXPECT_NEAR(turned.dot(phi.normalized()), phi.norm(), 0.05 * phi.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ShippedTaskTest, ::testing::ValuesIn(BuiltinTaskNames()));

}  // namespace
}  // namespace caper::opt
