#include "systems/planners/srb_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "optimization/jump_task/jump_task_loader.h"

namespace caper {
namespace {

opt::SrbTimingOptions Reduced() {
  opt::SrbTimingOptions options;
  options.knot_scale = 0.5;
  return options;
}

TEST(SrbPlanner, SolvesOnceAndCachesThePlan) {
  SrbPlanner planner(opt::LoadTask("lateral_jump"), Reduced());
  auto context = planner.CreateDefaultContext();
  const auto& plan = planner.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*context);
  ASSERT_TRUE(plan.ok()) << plan.report.backend_status;
  EXPECT_EQ(plan.task_name, "lateral_jump");
  ASSERT_EQ(plan.durations.size(), 2u);  // four legs, then flight
  double total = 0;
  for (double d : plan.durations) total += d;
  EXPECT_NEAR(plan.total_time(), total, 1e-12);
  // 100 Hz samples up to T.
  EXPECT_NEAR(plan.times.back(), total, 1e-12);
  EXPECT_NEAR(plan.times[1] - plan.times[0], 0.01, 1e-12);
  // Time passing does not recompute it; only a new task does.
  context->SetTime(1.0);
  planner.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*context);
  EXPECT_EQ(context->as_leaf().output_compute_count(0), 1);
}

TEST(SrbPlanner, AFailedSolveThrowsWithItsStatus) {
  opt::SrbTimingOptions options = Reduced();
  options.solver.max_iterations = 2;
  SrbPlanner planner(opt::LoadTask("lateral_jump"), options);
  auto context = planner.CreateDefaultContext();
  EXPECT_THAT([&] { planner.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*context); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr(
                  "SrbPlanner 'srb_planner': task 'lateral_jump': the SRB timing optimization "
                  "failed: ")));
}

}  // namespace
}  // namespace caper
