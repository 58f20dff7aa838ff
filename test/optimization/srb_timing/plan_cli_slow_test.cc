// `caper plan` on a task the SRB optimization cannot solve: exit 1, one line naming the task and
// the solver's status (slow: Ipopt takes ~14 s to declare it infeasible).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optimization/jump_task/jump_task_loader.h"
#include "test/support/cli_runner.h"

namespace caper::opt {
namespace {

TEST(PlanCliSlowTest, InfeasibleTaskExitsOneWithTheSolverStatus) {
  // The lateral jump with at most 20 N a foot: four feet cannot hold the 12.45 kg robot up.
  std::ifstream in(BuiltinTaskPath("lateral_jump"));
  const std::filesystem::path path =
      caper::testing::FreshTempDir("plan_cli_slow") / "too_weak.yaml";
  std::ofstream out(path);
  int replaced = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("normal_force:", 0) == 0) {
      line = "normal_force: [5.0, 20.0]";
      ++replaced;
    }
    out << line << "\n";
  }
  out.close();
  ASSERT_EQ(replaced, 1);
  const caper::testing::CliResult result = caper::testing::RunCaper("plan " + path.string());
  EXPECT_EQ(result.code, 1) << result.err;
  EXPECT_NE(result.out.find("FAILED"), std::string::npos) << result.out;
  EXPECT_EQ(result.err,
            "caper plan: lateral_jump: the SRB timing optimization failed: Ipopt: "
            "Infeasible_Problem_Detected\n");
}

}  // namespace
}  // namespace caper::opt
