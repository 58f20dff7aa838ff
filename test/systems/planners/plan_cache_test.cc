// The planner blocks' plan cache: keys that name everything a plan depends on (and nothing
// else), the blocks answering from a cache, and failed plans kept but never reused.

#include "systems/planners/plan_cache.h"

#include <memory>

#include <gtest/gtest.h>

#include "models/a1/a1_model.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "systems/planners/plan_key.h"
#include "systems/planners/srb_planner.h"

namespace caper {
namespace {

opt::SrbTimingOptions PlanCacheTestOptions() {
  opt::SrbTimingOptions options;
  options.knot_scale = 0.5;
  return options;
}

// A hand-made SRB plan: the key reads the plan's content, not how it was made.
opt::SrbPlan TwoSamplePlan() {
  opt::SrbPlan plan;
  plan.task_name = "lateral_jump";
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.phase_names = {"four_legs", "flight"};
  plan.stance_feet = {plan.feet, {}};
  plan.durations = {0.5, 0.3};
  plan.times = {0.0, 0.8};
  plan.position = Eigen::Matrix3Xd::Zero(3, 2);
  plan.velocity = Eigen::Matrix3Xd::Zero(3, 2);
  plan.angular_velocity = Eigen::Matrix3Xd::Zero(3, 2);
  plan.rotation.assign(2, Eigen::Matrix3d::Identity());
  plan.foot_positions.assign(2, Eigen::Matrix3Xd::Zero(3, 4));
  plan.forces.assign(2, Eigen::Matrix3Xd::Zero(3, 4));
  return plan;
}

TEST(PlanKey, TheSrbKeyNamesTheTaskAndTheOptionsThatChangeThePlan) {
  const opt::JumpTask task = opt::LoadTask("lateral_jump");
  const opt::SrbTimingOptions options = PlanCacheTestOptions();
  const std::string key = SrbPlanKey(task, options);
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(SrbPlanKey(task, options), key);

  opt::JumpTask moved = task;
  moved.target_position.y() += 1e-9;
  EXPECT_NE(SrbPlanKey(moved, options), key);
  opt::SrbTimingOptions finer = options;
  finer.knot_scale = 0.6;
  EXPECT_NE(SrbPlanKey(task, finer), key);
  opt::SrbTimingOptions tighter = options;
  tighter.solver.tolerance *= 0.1;
  EXPECT_NE(SrbPlanKey(task, tighter), key);
  opt::SrbTimingOptions ipopt_option = options;
  ipopt_option.solver.int_options["max_soc"] = 2;
  EXPECT_NE(SrbPlanKey(task, ipopt_option), key);

  // How the solve runs is not what it finds; nor does the SRB problem read full-body settings.
  opt::SrbTimingOptions verbose = options;
  verbose.solver.print_level = 5;
  verbose.solver.evaluation_threads = 2;
  verbose.solver.max_wall_time_s = 1.0;
  verbose.solver.iteration_callback = [](const opt::IterationInfo&) { return true; };
  EXPECT_EQ(SrbPlanKey(task, verbose), key);
  opt::JumpTask heavier_torque = task;
  heavier_torque.full_body.weight_torque *= 2.0;
  EXPECT_EQ(SrbPlanKey(heavier_torque, options), key);
  opt::JumpTask renamed_source = task;
  renamed_source.source = "/elsewhere/lateral_jump.yaml";
  EXPECT_EQ(SrbPlanKey(renamed_source, options), key);
}

TEST(PlanKey, TheJointKeyNamesTheModelTheInputPlanTheTaskAndTheOptions) {
  const opt::JumpTask task = opt::LoadTask("lateral_jump");
  const multibody::Model& model = a1::A1Model();
  const opt::SrbPlan srb = TwoSamplePlan();
  const FullBodyPlannerOptions options;
  const std::string key = JointPlanKey(model, task, srb, options);

  multibody::Model heavier = model;
  heavier.inertia[1] = multibody::SpatialInertia(
      heavier.inertia[1].mass() * 1.1, heavier.inertia[1].first_moment() * 1.1,
      heavier.inertia[1].rotational() * 1.1);
  EXPECT_NE(JointPlanKey(heavier, task, srb, options), key);
  opt::SrbPlan other = srb;
  other.forces[1](2, 0) = 1e-12;
  EXPECT_NE(JointPlanKey(model, task, other, options), key);
  opt::JumpTask weighted = task;
  weighted.full_body.weight_torque *= 2.0;
  EXPECT_NE(JointPlanKey(model, weighted, srb, options), key);
  FullBodyPlannerOptions exact = options;
  exact.full_body.exact_hessian = true;
  EXPECT_NE(JointPlanKey(model, task, srb, exact), key);
  FullBodyPlannerOptions no_extension = options;
  no_extension.landing_extension_time = 0.0;
  EXPECT_NE(JointPlanKey(model, task, srb, no_extension), key);

  FullBodyPlannerOptions limited = options;
  limited.full_body.solver.max_wall_time_s = 5.0;
  limited.full_body.solver.evaluation_threads = 1;
  EXPECT_EQ(JointPlanKey(model, task, srb, limited), key);
  opt::SrbPlan solved_slower = srb;
  solved_slower.report.solve_time_s = 12.0;
  EXPECT_EQ(JointPlanKey(model, task, solved_slower, options), key);
}

TEST(PlanCache, ASecondPlannerAnswersFromTheCache) {
  const opt::JumpTask task = opt::LoadTask("lateral_jump");
  auto cache = std::make_shared<MemoryPlanCache>();
  SrbPlanner first(task, PlanCacheTestOptions(), cache);
  const auto context = first.CreateDefaultContext();
  const opt::SrbPlan& solved = first.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*context);
  ASSERT_TRUE(solved.ok());
  EXPECT_FALSE(solved.report.from_cache);
  EXPECT_EQ(cache->stores(), 1);
  EXPECT_EQ(cache->hits(), 0);

  SrbPlanner second(task, PlanCacheTestOptions(), cache);
  const auto other = second.CreateDefaultContext();
  const opt::SrbPlan& cached = second.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*other);
  EXPECT_TRUE(cached.report.from_cache);
  EXPECT_EQ(cached.durations, solved.durations);
  EXPECT_EQ(cache->hits(), 1);
  EXPECT_EQ(cache->stores(), 1);
}

TEST(PlanCache, AFailedPlanIsKeptButNeverReused) {
  const opt::JumpTask task = opt::LoadTask("lateral_jump");
  opt::SrbTimingOptions options = PlanCacheTestOptions();
  options.solver.max_iterations = 2;
  auto cache = std::make_shared<MemoryPlanCache>();
  for (int attempt = 0; attempt < 2; ++attempt) {
    SrbPlanner planner(task, options, cache);
    const auto context = planner.CreateDefaultContext();
    EXPECT_THROW(planner.GetOutputPort("srb_plan").Eval<opt::SrbPlan>(*context),
                 std::runtime_error);
  }
  EXPECT_EQ(cache->stores(), 2);  // solved twice: the failure was not reused
  EXPECT_EQ(cache->hits(), 0);
  ASSERT_TRUE(cache->last_srb_plan().has_value());
  EXPECT_FALSE(cache->last_srb_plan()->ok());
  EXPECT_FALSE(cache->FindSrbPlan(SrbPlanKey(task, options)).has_value());
}

TEST(PlanCache, ABackingCacheIsAskedAndFilled) {
  auto backing = std::make_shared<MemoryPlanCache>();
  MemoryPlanCache front(backing);
  opt::SrbPlan plan = TwoSamplePlan();
  plan.report.success = true;
  front.StoreSrbPlan("k", plan);
  EXPECT_TRUE(backing->FindSrbPlan("k").has_value());
  MemoryPlanCache another(backing);
  EXPECT_TRUE(another.FindSrbPlan("k").has_value());
  EXPECT_FALSE(another.FindSrbPlan("other").has_value());
}

}  // namespace
}  // namespace caper
