#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "optimization/plan_io/joint_plan_io.h"
#include "optimization/plan_io/json_io.h"
#include "optimization/plan_io/srb_plan_io.h"

namespace caper::opt {
namespace {

JointPlan SmallJointPlan() {
  JointPlan plan;
  plan.task = "t";
  plan.dt = 0.01;
  plan.feet = {"FR", "FL"};
  plan.posing_time = 0.02;
  plan.q = Eigen::MatrixXd::Random(19, 4);
  plan.v = Eigen::MatrixXd::Random(18, 4);
  plan.joint_torques = Eigen::MatrixXd::Random(12, 4);
  plan.foot_positions = Eigen::MatrixXd::Random(6, 4);
  plan.foot_velocities = Eigen::MatrixXd::Random(6, 4);
  plan.contact_forces = Eigen::MatrixXd::Random(6, 4);
  return plan;
}

TEST(JointPlanIoTest, RoundTripIsExact) {
  const JointPlan plan = SmallJointPlan();
  const std::string path = ::testing::TempDir() + "/joint_plan_io_test.json";
  SaveJointPlan(plan, path);
  const JointPlan back = LoadJointPlan(path);
  EXPECT_EQ(back.task, plan.task);
  EXPECT_EQ(back.feet, plan.feet);
  EXPECT_EQ(back.dt, plan.dt);
  EXPECT_EQ(back.posing_time, plan.posing_time);
  EXPECT_EQ(back.q, plan.q);
  EXPECT_EQ(back.v, plan.v);
  EXPECT_EQ(back.joint_torques, plan.joint_torques);
  EXPECT_EQ(back.foot_positions, plan.foot_positions);
  EXPECT_EQ(back.foot_velocities, plan.foot_velocities);
  EXPECT_EQ(back.contact_forces, plan.contact_forces);
  std::remove(path.c_str());
}

TEST(JointPlanIoTest, ErrorsNameTheSourceAndKey) {
  nlohmann::json j = JointPlanToJson(SmallJointPlan());
  j.erase("dt");
  try {
    JointPlanFromJson(j, "plan.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan.json: key 'dt' is missing");
  }
  j = JointPlanToJson(SmallJointPlan());
  j["v"].erase(j["v"].begin());  // one knot short
  try {
    JointPlanFromJson(j, "plan.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan.json: every matrix needs 4 knots (as 'q' has)");
  }
  j = JointPlanToJson(SmallJointPlan());
  j["foot_positions"][1][2] = "x";
  try {
    JointPlanFromJson(j, "plan.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan.json: key 'foot_positions': entry (2, 1) is not a number");
  }
}

TEST(JsonIoTest, UnreadableAndMalformedFilesAreNamed) {
  EXPECT_THROW(ReadJsonFile("/nonexistent/caper.json"), std::runtime_error);
  const std::string path = ::testing::TempDir() + "/json_io_test.json";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("{ not json", f);
    std::fclose(f);
  }
  try {
    ReadJsonFile(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": not JSON", 0), 0u) << e.what();
  }
  std::remove(path.c_str());
}

TEST(SrbPlanIoTest, RoundTripKeepsTheSamplesAndReport) {
  SrbPlan plan;
  plan.task_name = "t";
  plan.feet = {"FR", "FL", "RR"};
  plan.phase_names = {"stance", "flight"};
  plan.durations = {0.3, 0.2};
  plan.phase_start_times = {0.0, 0.3};
  plan.stance_feet = {{"FR", "FL", "RR"}, {}};
  plan.times = {0.0, 0.25, 0.5};
  plan.position = Eigen::Matrix3Xd::Random(3, 3);
  plan.velocity = Eigen::Matrix3Xd::Random(3, 3);
  plan.angular_velocity = Eigen::Matrix3Xd::Random(3, 3);
  for (int i = 0; i < 3; ++i) {
    plan.rotation.push_back(Eigen::Matrix3d::Random());
    plan.foot_positions.push_back(Eigen::Matrix3Xd::Random(3, 3));
    plan.forces.push_back(Eigen::Matrix3Xd::Random(3, 3));
  }
  plan.report.status = SolverStatus::kAcceptable;
  plan.report.success = true;
  plan.report.iterations = 17;
  plan.report.solve_time_s = 0.5;
  const SrbPlan back = SrbPlanFromJson(SrbPlanToJson(plan), "srb.json");
  EXPECT_EQ(back.stance_feet, plan.stance_feet);
  EXPECT_EQ(back.durations, plan.durations);
  EXPECT_EQ(back.times, plan.times);
  EXPECT_EQ(back.position, plan.position);
  ASSERT_EQ(back.rotation.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.rotation[i], plan.rotation[i]);
    EXPECT_EQ(back.foot_positions[i], plan.foot_positions[i]);
    EXPECT_EQ(back.forces[i], plan.forces[i]);
  }
  EXPECT_EQ(back.report.status, SolverStatus::kAcceptable);
  EXPECT_TRUE(back.ok());
  EXPECT_EQ(back.report.iterations, 17);
  nlohmann::json j = SrbPlanToJson(plan);
  j["position"].erase(j["position"].begin());
  EXPECT_THROW(SrbPlanFromJson(j, "srb.json"), std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
