// The paper's Fig. 4/5 comparison on its own task (label `slow`: two full-body solves of the
// 0.6 m forward jump, minutes): the paper's manual 550 ms flight keeps the rear legs at their
// torque limit longer than the optimal timings, and a 100 ms flight gets no plan. Measured
// figures: benchmarks/RESULTS.md, "Ablations".

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "apps/ablation/ablation.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"

namespace caper::ablation {
namespace {

TEST(AblationSlowTest, ForwardJumpManualFlightSaturatesLonger) {
  opt::JumpTask task = opt::LoadTask("forward_jump");
  // Figs. 4-5 compare at the actuator limits: the shipped task's friction and limit margins off.
  task.friction = 0.6;
  task.full_body.effort_fraction = 1.0;
  task.full_body.speed_fraction = 1.0;
  const AblationOptions options;
  const opt::SrbPlan optimal = opt::SolveSrbTiming(task);
  ASSERT_TRUE(optimal.ok());
  const std::vector<TimingVariant> variants = PaperTimingVariants(task, optimal.durations);
  ASSERT_EQ(variants.size(), 3u);
  EXPECT_NEAR(variants[1].durations.back(), 0.55, 1e-12);
  const std::vector<TimingRow> rows = TimingAblation(task, variants, options);
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_TRUE(rows[0].planned) << rows[0].full_body_status;
  ASSERT_TRUE(rows[1].planned) << rows[1].full_body_status;
  EXPECT_GT(rows[1].rear.saturated_s, rows[0].rear.saturated_s);
  EXPECT_GT(rows[1].rear_applied.saturated_s, rows[0].rear_applied.saturated_s);
  EXPECT_FALSE(rows[2].planned);
  EXPECT_TRUE(rows[2].srb_status != "ok" || rows[2].full_body_status != "ok");
  EXPECT_TRUE(rows[0].outcome.success) << rows[0].outcome.failure;
}

}  // namespace
}  // namespace caper::ablation
