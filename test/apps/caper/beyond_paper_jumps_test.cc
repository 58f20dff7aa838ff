// Two of the jumps beyond the paper's (data/tasks/beyond_paper/): each plans and lands in the
// nominal closed loop, through `caper run` as a user runs a task file. Both solve in a few seconds.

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
  const nlohmann::json& sim = s["simulation"];
  EXPECT_TRUE(sim["success"].get<bool>()) << sim["failure"];
  EXPECT_FALSE(sim["body_contact"].get<bool>());
  EXPECT_LE(sim["final_position_error_m"].get<double>(), 0.1);
  EXPECT_LE(sim["max_tilt_after_landing_deg"].get<double>(), 30.0);
}

TEST(BeyondPaperJumpsTest, ShortForwardJumpLands) { ExpectLands("forward_jump_30cm"); }

TEST(BeyondPaperJumpsTest, DiagonalJumpWithYawLands) { ExpectLands("diagonal_right_yaw_m30"); }

}  // namespace
}  // namespace caper::cli
