// Two of the jumps beyond the paper's (data/tasks/beyond_paper/): each plans and lands in the
// nominal closed loop, through `caper run` as a user runs a task file, its plan within the
// physics bounds. Both solve in a few seconds. And a flip's plan at reduced size (10 ms knots
// instead of the task's 5 ms): its flight ballistic and its momentum following its forces.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/support/cli_runner.h"

namespace caper::cli {
namespace {

namespace fs = std::filesystem;

void ExpectLands(const std::string& name) {
  const fs::path dir = caper::testing::FreshTempDir("beyond_paper_" + name);
  const fs::path task = fs::path(CAPER_SOURCE_DIR) / "data/tasks/beyond_paper" / (name + ".yaml");
  const caper::testing::CliResult run = caper::testing::RunCaper(
      "run " + task.string() + " --out " + (dir / "run").string() + " --no-report --json");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json s = nlohmann::json::parse(run.out);
  EXPECT_EQ(s["task"], name);
  EXPECT_TRUE(s["full_body"]["physics"]["ok"].get<bool>()) << s["full_body"]["physics"].dump();
  const nlohmann::json& sim = s["simulation"];
  EXPECT_TRUE(sim["success"].get<bool>()) << sim["failure"];
  EXPECT_FALSE(sim["body_contact"].get<bool>());
  EXPECT_LE(sim["final_position_error_m"].get<double>(), 0.1);
  EXPECT_LE(sim["max_tilt_after_landing_deg"].get<double>(), 30.0);
}

TEST(BeyondPaperJumpsTest, ShortForwardJumpLands) { ExpectLands("forward_jump_30cm"); }

TEST(BeyondPaperJumpsTest, DiagonalJumpWithYawLands) { ExpectLands("diagonal_right_yaw_m30"); }

// The side flip (a full turn about the body x axis) on the momentum transcription at 10 ms knots
// with the plant's rolling contact:
// CheckPlanPhysics on the plan `caper optimize` writes (summary.json's full_body.physics), each
// figure within the bound the plan must keep (PlanPhysicsBounds).
TEST(BeyondPaperJumpsTest, SideFlipPlanObeysPhysics) {
  const fs::path dir = caper::testing::FreshTempDir("beyond_paper_side_flip");
  const fs::path task = fs::path(CAPER_SOURCE_DIR) / "data/tasks/beyond_paper/side_flip_flat.yaml";
  const caper::testing::CliResult run =
      caper::testing::RunCaper("optimize " + task.string() + " --dt 0.01 --out " +
                               (dir / "plan").string() + " --no-report --json");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json s = nlohmann::json::parse(run.out);
  ASSERT_EQ(s["full_body"]["status"], "ok");
  const nlohmann::json& physics = s["full_body"]["physics"];
  ASSERT_EQ(physics["flights"].size(), 1u);
  // A full turn: the flight's angular momentum is far above the drift's floor.
  const nlohmann::json& h = physics["flights"][0]["angular_momentum_nms"];
  EXPECT_GT(std::abs(h[0].get<double>()), 0.5) << h.dump();
  EXPECT_LE(physics["max_vertical_error"].get<double>(), 0.01);
  EXPECT_LE(physics["max_horizontal_acceleration_m_s2"].get<double>(), 0.05);
  EXPECT_LE(physics["max_angular_momentum_drift"].get<double>(), 0.005);
  EXPECT_LE(physics["max_stance_force_error"].get<double>(), 0.05);
  EXPECT_LE(physics["max_stance_angular_error"].get<double>(), 0.01);
  EXPECT_TRUE(physics["ok"].get<bool>());
}

}  // namespace
}  // namespace caper::cli
