// The 90 % bar under the default perturbations: `caper robust TASK --trials 100` (planning from
// scratch) for every jump measured at or above it (benchmarks/RESULTS.md, "Robustness"). The
// jumps still below the bar are listed there, not here: a test of them would only fail.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/support/cli_runner.h"

namespace caper::cli {
namespace {

namespace fs = std::filesystem;

class RobustBarSlowTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RobustBarSlowTest, LandsInNinetyPercentOfAHundredTrials) {
  const std::string task = GetParam();
  const fs::path dir = caper::testing::FreshTempDir("robust_bar");
  const bool builtin = task.find('/') == std::string::npos;
  const std::string path =
      builtin ? task : (fs::path(CAPER_SOURCE_DIR) / "data/tasks" / (task + ".yaml")).string();
  const caper::testing::CliResult run = caper::testing::RunCaper(
      "robust " + path + " --trials 100 --out " + (dir / "robust").string() + " --json");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["trials"], 100);
  EXPECT_GE(r["successes"].get<int>(), 90) << r["failures"].dump();
}

INSTANTIATE_TEST_SUITE_P(
    Jumps, RobustBarSlowTest,
    ::testing::Values("lateral_jump", "lateral_jump_down", "spin_jump_90", "diagonal_jump",
                      "beyond_paper/forward_jump_30cm", "beyond_paper/spin_jump_135",
                      "beyond_paper/diagonal_left_yaw45", "beyond_paper/diagonal_right_yaw_m30",
                      "beyond_paper/box_up_15cm", "beyond_paper/lateral_jump_20cm",
                      "beyond_paper/box_up_25cm", "beyond_paper/spin_jump_180"),
    [](const ::testing::TestParamInfo<std::string>& param) {
      return param.param.substr(param.param.find('/') + 1);
    });

}  // namespace
}  // namespace caper::cli
