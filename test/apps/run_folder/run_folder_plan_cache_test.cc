#include "apps/run_folder/run_folder_plan_cache.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test/support/cli_runner.h"

namespace caper::cli {
namespace {

namespace fs = std::filesystem;

opt::SrbPlan RunFolderTestPlan() {
  opt::SrbPlan plan;
  plan.task_name = "hop";
  plan.feet = {"FR"};
  plan.phase_names = {"stance"};
  plan.stance_feet = {{"FR"}};
  plan.durations = {0.5};
  plan.phase_start_times = {0.0};
  plan.times = {0.0, 0.5};
  plan.position = Eigen::Matrix3Xd::Random(3, 2);
  plan.velocity = Eigen::Matrix3Xd::Zero(3, 2);
  plan.angular_velocity = Eigen::Matrix3Xd::Zero(3, 2);
  plan.rotation.assign(2, Eigen::Matrix3d::Identity());
  plan.foot_positions.assign(2, Eigen::Matrix3Xd::Zero(3, 1));
  plan.forces.assign(2, Eigen::Matrix3Xd::Zero(3, 1));
  plan.report.success = true;
  plan.report.status = opt::SolverStatus::kSolved;
  return plan;
}

TEST(RunFolderPlanCache, AnswersOnlyUnderTheKeyItWasWrittenWith) {
  const fs::path dir = caper::testing::FreshTempDir("run_folder_cache");
  const opt::SrbPlan plan = RunFolderTestPlan();
  RunFolderPlanCache(dir.string(), true).StoreSrbPlan("key-a", plan);

  RunFolderPlanCache cache(dir.string(), true);
  const std::optional<opt::SrbPlan> found = cache.FindSrbPlan("key-a");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->position, plan.position);
  EXPECT_FALSE(cache.FindSrbPlan("key-b").has_value());
  EXPECT_FALSE(RunFolderPlanCache(dir.string(), false).FindSrbPlan("key-a").has_value());
  // Written through a temporary and a rename: nothing else is left in the folder.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "srb_plan.json");
    ++files;
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(RunFolderPlanCache, AFailedOrDamagedPlanIsNeverReused) {
  const fs::path dir = caper::testing::FreshTempDir("run_folder_cache_bad");
  opt::SrbPlan failed = RunFolderTestPlan();
  failed.report.success = false;
  RunFolderPlanCache cache(dir.string(), true);
  cache.StoreSrbPlan("key", failed);
  EXPECT_TRUE(fs::exists(dir / "srb_plan.json"));  // the folder shows what failed
  EXPECT_FALSE(cache.FindSrbPlan("key").has_value());
  ASSERT_TRUE(cache.last_srb_plan().has_value());
  EXPECT_FALSE(cache.last_srb_plan()->ok());

  cache.StoreSrbPlan("key", RunFolderTestPlan());
  std::string text;
  {
    std::ifstream in(dir / "srb_plan.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "srb_plan.json") << text.substr(0, text.size() / 2);  // truncated
  EXPECT_FALSE(RunFolderPlanCache(dir.string(), true).FindSrbPlan("key").has_value());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace caper::cli
