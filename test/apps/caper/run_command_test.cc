// `caper run`, `caper optimize` and `caper simulate` end to end: the whole Fig. 2 pipeline on a
// small forward hop (test/data/forward_hop.yaml: both optimizations, the 1 kHz/10 kHz closed loop
// on the A1 plant, the run folder), the plan cache, and bad input. About a minute on 2 cores:
// the one end-to-end jump of the default test run.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "models/a1/a1_parameters.h"
#include "optimization/plan_io/joint_plan_io.h"
#include "test/support/cli_runner.h"

namespace caper::cli {
namespace {

namespace fs = std::filesystem;
using caper::testing::CliResult;
using caper::testing::RunCaper;

// One test, because ctest runs each test in its own process and a solve is the expensive part:
// the first run is checked from several sides, then reused by the cache and simulate checks.
TEST(RunCommandTest, ForwardHopEndToEnd) {
  const fs::path dir = caper::testing::FreshTempDir("run_command");
  const fs::path task = dir / "forward_hop.yaml";  // a copy, so that changing it is safe
  fs::copy_file(fs::path(CAPER_SOURCE_DIR) / "test/data/forward_hop.yaml", task);
  const fs::path out = dir / "run";
  const std::string run = "run " + task.string() + " --out " + out.string() + " --json";
  const CliResult first = RunCaper(run);
  ASSERT_EQ(first.code, 0) << first.err;
  const nlohmann::json s = nlohmann::json::parse(first.out);

  {
    SCOPED_TRACE("the hop lands on its feet at the target");
    EXPECT_EQ(s["task"], "forward_hop");
    EXPECT_EQ(s["srb"]["status"], "ok");
    EXPECT_EQ(s["full_body"]["status"], "ok");
    EXPECT_FALSE(s["plans_from_cache"].get<bool>());
    const nlohmann::json& sim = s["simulation"];
    EXPECT_TRUE(sim["success"].get<bool>()) << sim["failure"];
    EXPECT_FALSE(sim["body_contact"].get<bool>());
    EXPECT_LE(sim["final_position_error_m"].get<double>(), 0.1);
    EXPECT_LE(sim["final_yaw_error_deg"].get<double>(), 10.0);
    EXPECT_GT(sim["touchdown_time_s"].get<double>(), 0.3);  // after the stance phase
    EXPECT_GT(sim["realtime_factor"].get<double>(), 0.0);
  }
  {
    SCOPED_TRACE("the optimized plan keeps (4) and the limits");
    EXPECT_LE(s["full_body"]["max_dynamics_residual"].get<double>(), 1e-6);
    EXPECT_LE(s["full_body"]["max_constraint_violation"].get<double>(), 1e-6);
    const opt::JointPlan plan = opt::LoadJointPlan((out / "joint_plan.json").string());
    const a1::A1Parameters a1;
    EXPECT_LE(plan.joint_torques.cwiseAbs().maxCoeff(), a1.max_joint_torque + 1e-6);
    EXPECT_LE(plan.v.bottomRows(12).cwiseAbs().maxCoeff(), a1.max_joint_speed + 1e-6);
    EXPECT_NEAR(plan.dt, 0.01, 1e-12);
    EXPECT_GT(plan.posing_time, 0.0);
  }
  {
    SCOPED_TRACE("the plan obeys physics (CheckPlanPhysics on the plan the controllers track)");
    const nlohmann::json& physics = s["full_body"]["physics"];
    ASSERT_EQ(physics["flights"].size(), 1u);
    EXPECT_TRUE(physics["ok"].get<bool>()) << physics.dump();
    EXPECT_LE(physics["max_vertical_error"].get<double>(), 0.01);
    EXPECT_LE(physics["max_horizontal_acceleration_m_s2"].get<double>(), 0.05);
    EXPECT_LE(physics["max_angular_momentum_drift"].get<double>(), 0.005);
    EXPECT_LE(physics["max_stance_force_error"].get<double>(), 0.05);
  }
  {
    SCOPED_TRACE("the run folder has the logs at 1 kHz");
    for (const char* file :
         {"summary.json", "task.yaml", "srb_plan.json", "joint_plan.json", "joint_plan.csv",
          "state.csv", "reference.csv", "torque.csv", "contact_forces.csv", "mode.csv"}) {
      EXPECT_TRUE(fs::exists(out / file)) << file;
    }
    std::ifstream state(out / "state.csv");
    std::string header, row0, row1;
    std::getline(state, header);
    std::getline(state, row0);
    std::getline(state, row1);
    EXPECT_EQ(header.rfind("time,x,y,z,qx,qy,qz,qw,FR_hip,FR_thigh,FR_calf,", 0), 0u) << header;
    EXPECT_NEAR(std::stod(row1) - std::stod(row0), 1e-3, 1e-9);
    std::ifstream mode(out / "mode.csv");
    std::getline(mode, header);
    EXPECT_EQ(header, "time,mode,FR,FL,RR,RL");
  }
  {
    SCOPED_TRACE("simulate re-runs the saved plans");
    const CliResult r = RunCaper("simulate " + out.string() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["simulation"]["success"].get<bool>());
  }
  {
    SCOPED_TRACE("the cache is used until the task changes (not its comments)");
    std::ofstream(task, std::ios::app) << "# a comment is not a different task\n";
    const CliResult again = RunCaper(run);
    ASSERT_EQ(again.code, 0) << again.err;
    const nlohmann::json a = nlohmann::json::parse(again.out);
    EXPECT_TRUE(a["plans_from_cache"].get<bool>());
    EXPECT_EQ(a["full_body"]["iterations"], s["full_body"]["iterations"]);
    EXPECT_EQ(a["simulation"]["final_position_error_m"], s["simulation"]["final_position_error_m"]);
    // The full-body weights change the full-body plan only: the SRB plan is still reused.
    std::ofstream(task, std::ios::app) << "  weights: {torque: 0.002}\n";
    const CliResult changed =
        RunCaper("optimize " + task.string() + " --out " + out.string() + " --json");
    ASSERT_EQ(changed.code, 0) << changed.err;
    const nlohmann::json c = nlohmann::json::parse(changed.out);
    EXPECT_FALSE(c["plans_from_cache"].get<bool>());
    EXPECT_TRUE(c["srb"]["from_cache"].get<bool>());
    EXPECT_FALSE(c["full_body"]["from_cache"].get<bool>());
  }
  {
    SCOPED_TRACE("plans of another run are not simulated against this task");
    const fs::path mixed = dir / "mixed";
    fs::copy(out, mixed, fs::copy_options::recursive);
    fs::remove(mixed / ".caper.lock");
    std::string yaml = caper::testing::ReadFileText(mixed / "task.yaml");
    const std::string name =
        nlohmann::json::parse(RunCaper("simulate " + out.string() + " --json").out)["task"];
    yaml.replace(yaml.find("name: " + name), 6 + name.size(), "name: another_task");
    std::ofstream(mixed / "task.yaml") << yaml;
    const CliResult r = RunCaper("simulate " + mixed.string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find((mixed / "srb_plan.json").string() + ": is the plan of task '" + name +
                         "', task.yaml is 'another_task' (files of different runs"),
              std::string::npos)
        << r.err;
  }
  {
    SCOPED_TRACE("an SRB plan whose phases last longer than the joint plan is of another run");
    const fs::path longer = dir / "longer";
    fs::copy(out, longer, fs::copy_options::recursive);
    fs::remove(longer / ".caper.lock");
    nlohmann::json srb = nlohmann::json::parse(std::ifstream(longer / "srb_plan.json"));
    const double last = srb["durations"].back().get<double>();
    srb["durations"].back() = last + 0.1;  // beyond the knots' rounding (half a step a phase)
    std::ofstream(longer / "srb_plan.json") << srb.dump();
    const CliResult r = RunCaper("simulate " + longer.string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find((longer / "joint_plan.json").string() + ": lasts "), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(files of different runs"), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

TEST(RunCommandErrorsTest, BadInputExitsTwoWithOneLine) {
  CliResult r = RunCaper("run no_such_task --out /tmp/caper_never");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such_task"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  // A bad command-line value: one line naming the option, code 2 (not CLI11's own codes).
  for (const char* args :
       {"run lateral_jump --dt 1", "ablate timing --dt 0.001", "optimize lateral_jump --dt fast"}) {
    r = RunCaper(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err.rfind("caper: --dt: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }

  // NaN, infinite and absurd numbers: CLI11's own range checks let NaN through.
  for (const auto& [args, option] :
       {std::pair{"run lateral_jump --max-solve-time nan", "--max-solve-time"},
        std::pair{"run lateral_jump --knot-scale 1e9", "--knot-scale"},
        std::pair{"robust lateral_jump --knot-scale inf", "--knot-scale"},
        std::pair{"simulate /tmp --friction nan", "--friction"}}) {
    r = RunCaper(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err.rfind(std::string("caper: ") + option + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("is not a number in"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }

  EXPECT_EQ(RunCaper("run --help").code, 0);  // help is not an error

  r = RunCaper("simulate /nonexistent/caper_run");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "caper simulate: /nonexistent/caper_run: no such run folder\n");

  const fs::path dir = caper::testing::FreshTempDir("run_command_bad");
  fs::copy_file(fs::path(CAPER_SOURCE_DIR) / "test/data/forward_hop.yaml", dir / "task.yaml");
  std::ofstream(dir / "srb_plan.json") << "{";
  r = RunCaper("simulate " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir / "srb_plan.json").string() + ": not JSON"), std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

// SIGINT in the middle of a full-body solve (the barrel roll's takes 10-40 s here; the signal
// comes 3 s in): Ipopt stops at its next iteration, the run writes its summary with the stop as
// the failure, says it was interrupted, exits 130, and leaves no temporary file.
TEST(RunCommandInterruptTest, SigintStopsTheSolveAndLeavesCompleteFiles) {
  const fs::path dir = caper::testing::FreshTempDir("run_interrupted");
  const fs::path out = dir / "run";
  const std::string command = "timeout --preserve-status -s INT 3 " + std::string(CAPER_CLI) +
                              " run barrel_roll --no-report --out " + out.string() + " >" +
                              (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const std::string err = caper::testing::ReadFileText(dir / "err.txt");
  EXPECT_EQ(WEXITSTATUS(status), 130) << err;
  EXPECT_NE(err.find("caper: interrupted by SIGINT"), std::string::npos) << err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(summary.count("simulation"), 0u);  // it never got to the closed loop
  EXPECT_NE(summary.dump().find("User_Requested_Stop"), std::string::npos) << summary.dump(1);
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
  fs::remove_all(dir);
}

// Two runs into one folder: the second says the folder is being written and exits 2 at once,
// without touching it; the first is then interrupted.
TEST(RunCommandInterruptTest, ASecondRunIntoABusyFolderExitsTwo) {
  const fs::path dir = caper::testing::FreshTempDir("run_locked");
  const fs::path out = dir / "run";
  const std::string first = "timeout -s INT 4 " + std::string(CAPER_CLI) +
                            " run barrel_roll --no-report --out " + out.string() +
                            " >/dev/null 2>&1 &";
  ASSERT_EQ(std::system(first.c_str()), 0);
  for (int i = 0; i < 100 && !fs::exists(out / ".caper.lock"); ++i) {
    std::system("sleep 0.02");
  }
  const CliResult second = RunCaper("run lateral_jump --out " + out.string());
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_EQ(second.err, "caper run: " + out.string() +
                            ": another caper process is writing this folder; wait for it to "
                            "finish or choose another --out\n");
  std::system("sleep 4.5");  // the first is interrupted at 4 s and exits
  fs::remove_all(dir);
}

}  // namespace
}  // namespace caper::cli
