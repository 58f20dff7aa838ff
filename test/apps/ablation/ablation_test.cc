// The ablations (apps/ablation/ablation.h, beside the paper's §IV-B) on the small forward hop
// (test/data/forward_hop.yaml), each asserting the direction the physics implies: a too-short
// flight gets no plan, a longer manual flight saturates the rear legs at least as long as the
// optimal timings, the integrators agree on the hop's success, friction 1.0 still lands it, and
// Ipopt and NLopt find the same SRB optimum; and on the small spin hop (test/data/spin_hop.yaml)
// the SRB + kinematics baseline (SrbKinematicsPlanner, paper Fig. 3) turns less of the way than the
// full-body plan in closed loop. ctest runs each TEST in its own process, so the expensive solves
// are shared inside one TEST.

#include "apps/ablation/ablation.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "systems/planners/full_body_planner.h"
#include "systems/planners/manual_timing_planner.h"
#include "systems/planners/srb_kinematics_planner.h"
#include "systems/plant/a1_plant.h"
#include "test/support/cli_runner.h"

namespace caper::ablation {
namespace {

namespace fs = std::filesystem;

opt::JumpTask Hop() {
  return opt::LoadTask(std::string(CAPER_SOURCE_DIR) + "/test/data/forward_hop.yaml");
}

TEST(AblationTest, FixedTimingsAndSaturationMeasure) {
  const opt::JumpTask hop = Hop();
  const opt::JumpTask fixed = TaskWithFixedTimings(hop, {0.5, 0.05});
  EXPECT_EQ(fixed.phases[1].min_duration, 0.05);
  EXPECT_EQ(fixed.phases[1].max_duration, 0.05);
  EXPECT_LE(fixed.min_total_time, 0.55);
  EXPECT_THROW(TaskWithFixedTimings(hop, {0.5}), std::invalid_argument);
  EXPECT_THROW(TaskWithFixedTimings(hop, {0.5, 0.0}), std::invalid_argument);

  opt::JointPlan plan;
  plan.dt = 0.01;
  plan.joint_torques = Eigen::MatrixXd::Zero(12, 5);
  plan.q = Eigen::MatrixXd::Zero(19, 5);
  plan.joint_torques(7, 1) = -33.4;  // saturated (≥ 0.99 · 33.5 = 33.165)
  plan.joint_torques(8, 2) = 33.5;
  plan.joint_torques(0, 3) = 33.5;  // a front joint: not counted
  const TorqueSaturation s = PlanTorqueSaturation(plan, {6, 7, 8, 9, 10, 11}, 33.5, 0.99);
  EXPECT_DOUBLE_EQ(s.peak_nm, 33.5);
  EXPECT_NEAR(s.saturated_s, 0.02, 1e-12);
  EXPECT_THROW(PlanTorqueSaturation(plan, {12}, 33.5, 0.99), std::invalid_argument);
}

// The paper's Fig. 4/5 comparison on the hop: optimal timings, a long manual flight (the task's
// upper bound, 300 ms) and a flight too short for the legs (30 ms). Full-body solves are capped
// (Ipopt's max_cpu_time) so that the default run stays short: a capped solve is reported with its
// status like any failure, and its last iterate's torques are still measured. The too-short
// flight's solve is capped at 10 s: Ipopt needs several times that to call it infeasible, and
// this test asserts only that the row failed and names the stage.
TEST(AblationTest, TimingManualAgainstOptimal) {
  const opt::JumpTask hop = Hop();
  AblationOptions options;
  options.simulation.pipeline.full_body.full_body.solver.max_wall_time_s = 45.0;
  std::vector<TimingRow> rows =
      TimingAblation(hop, {{"optimal", {}}, {"manual long", {0.4, 0.3}}}, options);
  options.simulation.pipeline.full_body.full_body.solver.max_wall_time_s = 10.0;
  for (TimingRow& row : TimingAblation(hop, {{"too short", {0.4, 0.03}}}, options)) {
    rows.push_back(std::move(row));
  }
  ASSERT_EQ(rows.size(), 3u);
  const TimingRow &optimal = rows[0], &manual = rows[1], &too_short = rows[2];

  EXPECT_TRUE(optimal.planned) << optimal.srb_status << " / " << optimal.full_body_status;
  EXPECT_TRUE(optimal.simulated);
  EXPECT_TRUE(optimal.outcome.success) << optimal.outcome.failure;
  ASSERT_EQ(manual.durations.size(), 2u);
  EXPECT_NEAR(manual.durations[1], 0.3, 1e-9);  // the planner kept the manual timings
  EXPECT_GE(manual.rear.saturated_s, optimal.rear.saturated_s);
  EXPECT_GT(manual.rear.peak_nm, 0.0);
  // The too-short flight gets no plan, and the row says which stage failed.
  EXPECT_FALSE(too_short.planned);
  EXPECT_FALSE(too_short.simulated);
  EXPECT_TRUE(too_short.srb_status != "ok" || too_short.full_body_status != "ok");

  const AblationTable table = TimingTable(hop, rows);
  EXPECT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.json["rows"].size(), 3u);
  EXPECT_FALSE(table.json["rows"][2]["planned"].get<bool>());
  for (const auto& row : table.rows) EXPECT_EQ(row.size(), table.columns.size());
  const std::string md = ToMarkdown(table);
  std::cout << md;
  EXPECT_NE(md.find("| too short |"), std::string::npos) << md;
}

// Landing, integrator and plant ablations on one plan of the hop.
TEST(AblationTest, LandingIntegratorAndPlantOnTheHop) {
  const opt::JumpTask hop = Hop();
  const opt::SrbPlan srb = opt::SolveSrbTiming(hop);
  ASSERT_TRUE(srb.ok());
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  const opt::FullBodyResult full_body = PlanFullBody(plant->model(), hop, srb);
  ASSERT_TRUE(full_body.ok()) << full_body.solver.backend_status;
  const opt::JointPlan& plan = full_body.plan;
  const double weight = plant->model().TotalMass() * 9.81;
  const AblationOptions options;

  {
    SCOPED_TRACE("landing: QP against a posture PD");
    const std::vector<LandingRow> rows = LandingAblation(hop, srb, plan, options);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_TRUE(rows[0].outcome.success) << rows[0].outcome.failure;
    for (const LandingRow& r : rows) {
      EXPECT_GT(r.outcome.touchdown_time_s, 0.3) << r.controller;
      EXPECT_GT(r.peak_normal_force_n, weight) << r.controller;  // an impact, not a rest
      EXPECT_GE(r.peak_normal_force_n, r.peak_foot_force_n);
      EXPECT_GE(r.max_tilt_deg, r.outcome.final_tilt_deg - 1e-9);
    }
    EXPECT_EQ(LandingTable(hop, rows).rows.size(), 2u);
  }
  {
    SCOPED_TRACE("integrator: every method on the same plans");
    const std::vector<IntegratorRow> rows = IntegratorAblation(hop, srb, plan, options);
    ASSERT_EQ(rows.size(), AllPlantIntegrators().size());
    EXPECT_EQ(rows[0].integrator, PlantIntegratorName(kDefaultPlantIntegrator));
    for (const IntegratorRow& r : rows) {
      EXPECT_EQ(r.outcome.success, rows[0].outcome.success) << r.integrator;
      EXPECT_NEAR(r.outcome.final_position_error_m, rows[0].outcome.final_position_error_m, 0.02)
          << r.integrator;
      EXPECT_GT(r.outcome.realtime_factor, 0.0);
    }
    EXPECT_TRUE(rows[0].outcome.success) << rows[0].outcome.failure;
  }
  {
    SCOPED_TRACE("plant: heavier, less and more friction, plans unchanged");
    const std::unique_ptr<MultibodyPlant> heavy = MakeHeavierA1Plant(hop, 1.1);
    EXPECT_NEAR(heavy->model().TotalMass(), 1.1 * plant->model().TotalMass(), 1e-9);
    const std::vector<PlantRow> rows = PlantAblation(hop, srb, plan, options);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_TRUE(rows[0].outcome.success) << rows[0].outcome.failure;
    EXPECT_EQ(rows[3].plant, "friction 1.0");
    EXPECT_TRUE(rows[3].outcome.success) << rows[3].outcome.failure;
    EXPECT_EQ(PlantTable(hop, rows).json["rows"].size(), 4u);
  }
}

TEST(AblationTest, SolverIpoptAndNloptAgreeOnAReducedHop) {
  const opt::JumpTask hop = Hop();
  const std::vector<SolverRow> rows = SolverAblation(hop, 0.4);
  ASSERT_EQ(rows.size(), 2u);
  for (const SolverRow& r : rows) EXPECT_TRUE(r.report.success) << r.backend;
  EXPECT_NEAR(rows[1].report.objective, rows[0].report.objective,
              1e-3 * std::abs(rows[0].report.objective));
  for (size_t i = 0; i < rows[0].durations.size(); ++i) {
    EXPECT_NEAR(rows[1].durations[i], rows[0].durations[i], 5e-3);
  }
}

// The paper's Fig. 3 on the small spin hop (45° of yaw in place): the same SRB plan through the
// full-body planner and through the SRB + kinematics baseline, each in closed loop. The baseline's
// plan ends at the SRB's heading, but without the legs' dynamics the robot turns less of the way
// by touchdown than on the full-body plan (afterwards the landing QP servoes the heading with the
// feet down, so the heading 1 s later is reported, not compared). One full-body solve, two runs.
TEST(AblationTest, ModelBaselineTurnsLessThanTheFullBodyPlanInClosedLoop) {
  const opt::JumpTask spin =
      opt::LoadTask(std::string(CAPER_SOURCE_DIR) + "/test/data/spin_hop.yaml");
  const opt::SrbPlan srb = opt::SolveSrbTiming(spin);
  ASSERT_TRUE(srb.ok()) << srb.report.backend_status;
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  const opt::FullBodyResult full_body = PlanFullBody(plant->model(), spin, srb);
  ASSERT_TRUE(full_body.ok()) << full_body.solver.backend_status;
  const AblationOptions options;
  const std::vector<ModelRow> rows = ModelAblation(spin, srb, full_body.plan, options);
  ASSERT_EQ(rows.size(), 2u);
  const ModelRow &standard = rows[0], &baseline = rows[1];
  ASSERT_TRUE(standard.simulated);
  ASSERT_TRUE(baseline.planned) << baseline.status;
  ASSERT_TRUE(baseline.simulated);
  EXPECT_NEAR(standard.target_yaw_deg, 45.0, 1e-9);
  EXPECT_GT(standard.outcome.touchdown_time_s, 0.0);
  EXPECT_GT(baseline.outcome.touchdown_time_s, 0.0);
  EXPECT_TRUE(standard.outcome.success) << standard.outcome.failure;
  // The baseline's plan aims at the target heading; its shortfall is the closed loop's.
  EXPECT_LT(std::abs(baseline.plan_final_yaw_deg - baseline.target_yaw_deg), 1.0);
  EXPECT_GT(baseline.touchdown_yaw_error_deg,
            std::abs(baseline.plan_final_yaw_deg - baseline.target_yaw_deg));
  // Fig. 3's direction: the baseline falls short of the turn, by more than the full-body plan.
  EXPECT_LT(baseline.touchdown_yaw_deg, baseline.target_yaw_deg);
  EXPECT_GT(baseline.touchdown_yaw_error_deg, standard.touchdown_yaw_error_deg);
  EXPECT_FALSE(standard.kinematics_baseline);
  EXPECT_TRUE(baseline.kinematics_baseline);

  const AblationTable table = ModelTable(spin, rows);
  ASSERT_EQ(table.rows.size(), 2u);
  for (const auto& row : table.rows) EXPECT_EQ(row.size(), table.columns.size());
  EXPECT_EQ(table.json["rows"].size(), 2u);
  EXPECT_DOUBLE_EQ(table.json["rows"][1]["touchdown_yaw_error_deg"].get<double>(),
                   baseline.touchdown_yaw_error_deg);
  const std::string md = ToMarkdown(table);
  std::cout << md;
  EXPECT_NE(md.find("| SRB + full-body kinematics (ref. [9]) | ok |"), std::string::npos) << md;
}

// `caper ablate model` on the spin hop, coarse (full-body dt 20 ms, half the SRB knots, about
// 10 s): the table of both planners, as Markdown and JSON.
TEST(AblationTest, CliModelWritesBothPlannersRows) {
  using caper::testing::RunCaper;
  const fs::path out = caper::testing::FreshTempDir("ablate_model_cli");
  const std::string spin = std::string(CAPER_SOURCE_DIR) + "/test/data/spin_hop.yaml";
  const auto r =
      RunCaper("ablate model " + spin + " --dt 0.02 --knot-scale 0.5 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("### model: spin_hop"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| SRB + full-body kinematics (ref. [9]) |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not implemented"), std::string::npos) << r.out;
  const std::string md = caper::testing::ReadFileText(out / "ablation.md");
  EXPECT_NE(md.find("| full-body TO (standard) |"), std::string::npos) << md;
  const nlohmann::json j =
      nlohmann::json::parse(caper::testing::ReadFileText(out / "ablation.json"));
  EXPECT_EQ(j["ablation"], "model");
  EXPECT_EQ(j["task"], "spin_hop");
  EXPECT_EQ(j["dt_s"], 0.02);
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const auto& row : j["rows"]) {
    EXPECT_TRUE(row["planned"].get<bool>()) << row["status"];
    EXPECT_TRUE(row.contains("touchdown_yaw_error_deg"));
    EXPECT_TRUE(row["closed_loop"].contains("final_yaw_error_deg")) << row;
  }
  EXPECT_EQ(j["rows"][1]["planner"], "SRB + full-body kinematics (ref. [9])");
  EXPECT_TRUE(fs::exists(out / "plan" / "joint_plan.json"));  // the standard plan, cached
}

TEST(AblationTest, CliWritesTheTableAndRejectsBadInput) {
  using caper::testing::RunCaper;
  const fs::path out = caper::testing::FreshTempDir("ablate_cli");
  const std::string hop = std::string(CAPER_SOURCE_DIR) + "/test/data/forward_hop.yaml";
  const auto r = RunCaper("ablate solver " + hop + " --knot-scale 0.3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| NLopt SLSQP |"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "ablation.md"));
  const nlohmann::json j =
      nlohmann::json::parse(caper::testing::ReadFileText(out / "ablation.json"));
  EXPECT_EQ(j["ablation"], "solver");
  EXPECT_EQ(j["rows"].size(), 2u);

  for (const std::string& bad :
       std::vector<std::string>{"ablate bogus", "ablate solver no_such_task",
                                "ablate solver " + hop + " --knot-scale -1"}) {
    const auto b = RunCaper(bad + " --out " + (out / "bad").string());
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  }
}

}  // namespace
}  // namespace caper::ablation
