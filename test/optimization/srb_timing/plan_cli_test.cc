// `caper plan` and `caper tasks`: runs the built binary (CAPER_CLI) on good and bad inputs.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "optimization/jump_task/jump_task_loader.h"
#include "test/support/cli_runner.h"

namespace caper::opt {
namespace {

using Result = caper::testing::CliResult;
using caper::testing::RunCaper;

std::filesystem::path TempDir() { return caper::testing::FreshTempDir("plan_cli"); }

Result RunCli(const std::string& args) { return RunCaper(args); }

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  return lines;
}

TEST(PlanCliTest, JsonSummaryOfASolvedTask) {
  const Result result = RunCli("plan lateral_jump --json");
  ASSERT_EQ(result.code, 0) << result.err;
  const nlohmann::json out = nlohmann::json::parse(result.out);
  for (const char* key : {"task", "status", "timings_s", "total_time_s", "solve_time_s",
                          "iterations", "max_so3_error", "max_constraint_violation"}) {
    EXPECT_TRUE(out.contains(key)) << key;
  }
  EXPECT_EQ(out["task"], "lateral_jump");
  EXPECT_EQ(out["status"], "ok");
  // Two phases (four legs, flight) within the task file's bounds, summing to the total.
  const JumpTask task = LoadTask("lateral_jump");
  ASSERT_EQ(out["timings_s"].size(), task.phases.size());
  double sum = 0.0;
  for (size_t i = 0; i < task.phases.size(); ++i) {
    const double t = out["timings_s"][i];
    EXPECT_GE(t, task.phases[i].min_duration - 1e-6);
    EXPECT_LE(t, task.phases[i].max_duration + 1e-6);
    sum += t;
  }
  EXPECT_NEAR(out["total_time_s"].get<double>(), sum, 1e-9);
  EXPECT_GT(out["iterations"].get<int>(), 0);
  EXPECT_GT(out["solve_time_s"].get<double>(), 0.0);
  EXPECT_LE(out["max_so3_error"].get<double>(), 1e-6);
  EXPECT_LE(out["max_constraint_violation"].get<double>(), 1e-6);
}

TEST(PlanCliTest, UnknownTaskExitsTwoNamingIt) {
  const Result result = RunCli("plan no_such_jump --json");
  EXPECT_EQ(result.code, 2);
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_EQ(CountLines(result.err), 1) << result.err;
  EXPECT_EQ(result.err.rfind("caper plan: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("no_such_jump"), std::string::npos) << result.err;
}

TEST(PlanCliTest, UnknownKeyInAYamlFileExitsTwoNamingFileLineAndKey) {
  // The lateral jump's file with one unknown top-level key inserted as line 3.
  std::ifstream in(BuiltinTaskPath("lateral_jump"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 3u);
  lines.insert(lines.begin() + 2, "jump_height: 0.5");
  const std::filesystem::path path = TempDir() / "bad_key.yaml";
  {
    std::ofstream file(path);
    for (const std::string& line : lines) file << line << "\n";
  }
  const Result result = RunCli("plan " + path.string());
  EXPECT_EQ(result.code, 2);
  EXPECT_EQ(CountLines(result.err), 1) << result.err;
  EXPECT_NE(result.err.find(path.string() + ":3: jump_height"), std::string::npos) << result.err;
}

TEST(TasksCliTest, ListsTheEightBuiltInTasks) {
  const Result result = RunCli("tasks");
  ASSERT_EQ(result.code, 0) << result.err;
  const std::vector<std::string> expected = {
      "barrel_roll",  "diagonal_jump", "double_backflip",   "double_barrel_roll",
      "forward_jump", "lateral_jump",  "lateral_jump_down", "spin_jump_90"};
  std::istringstream lines(result.out);
  std::vector<std::string> names;
  for (std::string line; std::getline(lines, line);) {
    names.push_back(line.substr(0, line.find(' ')));
  }
  EXPECT_EQ(names, expected);
  EXPECT_EQ(BuiltinTaskNames(), expected);
}

}  // namespace
}  // namespace caper::opt
