#include "optimization/jump_task/jump_task_writer.h"

#include <string>

#include <gtest/gtest.h>

#include "optimization/jump_task/jump_task_loader.h"

namespace caper::opt {
namespace {

// Every field that the writer must carry, compared exactly.
void ExpectSameTask(const JumpTask& a, const JumpTask& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.feet, b.feet);
  EXPECT_EQ(a.start_position, b.start_position);
  EXPECT_EQ(a.start_rotation_vector, b.start_rotation_vector);
  EXPECT_EQ(a.target_position, b.target_position);
  EXPECT_EQ(a.target_rotation_vector, b.target_rotation_vector);
  ASSERT_EQ(a.platforms.size(), b.platforms.size());
  for (size_t i = 0; i < a.platforms.size(); ++i) {
    EXPECT_EQ(a.platforms[i].name, b.platforms[i].name);
    EXPECT_EQ(a.platforms[i].center, b.platforms[i].center);
    EXPECT_EQ(a.platforms[i].size, b.platforms[i].size);
  }
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (size_t i = 0; i < a.phases.size(); ++i) {
    EXPECT_EQ(a.phases[i].name, b.phases[i].name);
    EXPECT_EQ(a.phases[i].stance_feet, b.phases[i].stance_feet);
    EXPECT_EQ(a.phases[i].knots, b.phases[i].knots);
    EXPECT_EQ(a.phases[i].min_duration, b.phases[i].min_duration);
    EXPECT_EQ(a.phases[i].max_duration, b.phases[i].max_duration);
    EXPECT_EQ(a.phases[i].initial_duration, b.phases[i].initial_duration);
  }
  EXPECT_EQ(a.min_total_time, b.min_total_time);
  EXPECT_EQ(a.max_total_time, b.max_total_time);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.min_normal_force, b.min_normal_force);
  EXPECT_EQ(a.max_normal_force, b.max_normal_force);
  EXPECT_EQ(a.min_body_clearance, b.min_body_clearance);
  EXPECT_EQ(a.min_foot_clearance, b.min_foot_clearance);
  ASSERT_EQ(a.foot_workspaces.size(), b.foot_workspaces.size());
  for (size_t i = 0; i < a.foot_workspaces.size(); ++i) {
    EXPECT_EQ(a.foot_workspaces[i].foot, b.foot_workspaces[i].foot);
    EXPECT_EQ(a.foot_workspaces[i].center, b.foot_workspaces[i].center);
    EXPECT_EQ(a.foot_workspaces[i].radius, b.foot_workspaces[i].radius);
  }
  EXPECT_EQ(a.srb_weights.angular_velocity, b.srb_weights.angular_velocity);
  EXPECT_EQ(a.srb_weights.force, b.srb_weights.force);
  EXPECT_EQ(a.srb_weights.rotation, b.srb_weights.rotation);
  EXPECT_EQ(a.srb_weights.touchdown_velocity, b.srb_weights.touchdown_velocity);
  EXPECT_EQ(a.taylor_exponential, b.taylor_exponential);
  const FullBodySettings &fa = a.full_body, &fb = b.full_body;
  EXPECT_EQ(fa.pre_landing_knots, fb.pre_landing_knots);
  EXPECT_EQ(fa.final_joint_angles, fb.final_joint_angles);
  EXPECT_EQ(fa.weight_configuration, fb.weight_configuration);
  EXPECT_EQ(fa.weight_torque, fb.weight_torque);
  EXPECT_EQ(fa.weight_terminal, fb.weight_terminal);
  EXPECT_EQ(fa.min_normal_force, fb.min_normal_force);
  EXPECT_EQ(fa.dt, fb.dt);
  EXPECT_EQ(fa.phase_dt, fb.phase_dt);
  EXPECT_EQ(fa.momentum_transcription, fb.momentum_transcription);
  EXPECT_EQ(fa.rolling_contact, fb.rolling_contact);
  EXPECT_EQ(fa.joint_friction, fb.joint_friction);
}

TEST(JumpTaskWriter, EveryShippedTaskRoundTripsExactly) {
  for (const std::string& name : BuiltinTaskNames()) {
    SCOPED_TRACE(name);
    const JumpTask task = LoadTask(name);
    const std::string yaml = JumpTaskToYaml(task);
    const JumpTask again = ParseJumpTask(yaml, name + " (written)");
    ExpectSameTask(task, again);
    EXPECT_EQ(JumpTaskToYaml(again), yaml);
  }
}

TEST(JumpTaskWriter, NumbersKeepEveryBit) {
  JumpTask task = LoadTask("lateral_jump");
  task.target_position.x() = 0.1 + 0.2;  // 0.30000000000000004
  task.friction = 1.0 / 3.0;
  task.full_body.phase_dt = {{"flight", 0.005}};
  task.full_body.final_joint_angles.assign(12, -1.0 / 7.0);
  const JumpTask again = ParseJumpTask(JumpTaskToYaml(task), "written");
  ExpectSameTask(task, again);
}

}  // namespace
}  // namespace caper::opt
