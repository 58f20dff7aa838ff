#include "apps/ablation/ablation.h"
#include "framework/math/format_fixed.h"
#include "systems/pipeline/jump_outcome_json.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlopt.hpp>

#include "framework/core/diagram_builder.h"
#include "framework/math/so3.h"
#include "framework/primitives/constant_value_source.h"
#include "models/a1/a1_model.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/jump_task/task_terrain.h"
#include "optimization/nlp/nlopt_solver.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "systems/controllers/posture_pd_controller.h"
#include "systems/planners/full_body_planner.h"
#include "systems/planners/manual_timing_planner.h"
#include "systems/planners/srb_kinematics_planner.h"
#include "systems/plant/a1_plant.h"
#include "systems/plant/plant_integrator.h"

namespace caper::ablation {
namespace {

using math::FormatFixed;

using nlohmann::ordered_json;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::string Durations(const std::vector<double>& durations) {
  std::string s;
  for (const double d : durations) s += (s.empty() ? "" : " / ") + FormatFixed(d * 1e3, 0);
  return s + " ms";
}

// "failed: <block>: ... failed: Ipopt: X (status y)" -> "failed: Ipopt: X (status y)".
std::string ShortStatus(const std::string& status) {
  const size_t at = status.rfind(" failed: ");
  return at == std::string::npos ? status : "failed: " + status.substr(at + 9);
}

std::string Verdict(const JumpOutcome& o) { return o.success ? "success" : "FAIL: " + o.failure; }

AblationTable NewTable(const std::string& ablation, const opt::JumpTask& task,
                       std::vector<std::string> columns) {
  AblationTable t;
  t.ablation = ablation;
  t.task = task.name;
  t.columns = std::move(columns);
  t.json["ablation"] = ablation;
  t.json["task"] = task.name;
  t.json["rows"] = ordered_json::array();
  return t;
}

// Heading (world-z yaw, deg) of the trunk in a configuration or state (quaternion at 3..6).
double YawDeg(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return math::Heading(math::QuaternionToRotation(q.segment<4>(3))) * kDeg;
}

double TiltDeg(const Eigen::Ref<const Eigen::VectorXd>& state) {
  return math::Tilt(math::QuaternionToRotation(state.segment<4>(3))) * kDeg;
}

}  // namespace

std::string ToMarkdown(const AblationTable& table) {
  std::ostringstream out;
  out << "### " << table.ablation << ": " << table.task << "\n\n|";
  for (const std::string& c : table.columns) out << " " << c << " |";
  out << "\n|";
  for (size_t i = 0; i < table.columns.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& row : table.rows) {
    out << "|";
    for (const std::string& cell : row) out << " " << cell << " |";
    out << "\n";
  }
  if (!table.notes.empty()) out << "\n" << table.notes << "\n";
  return out.str();
}

TorqueSaturation PlanTorqueSaturation(const opt::JointPlan& plan, const std::vector<int>& joints,
                                      double limit_nm, double fraction) {
  TorqueSaturation s;
  for (int k = 0; k < plan.num_knots(); ++k) {
    bool saturated = false;
    for (const int j : joints) {
      if (j < 0 || j >= plan.num_joints()) {
        throw std::invalid_argument("PlanTorqueSaturation: joint index " + std::to_string(j) +
                                    " is not one of the plan's " +
                                    std::to_string(plan.num_joints()) + " joints");
      }
      const double tau = std::abs(plan.joint_torques(j, k));
      s.peak_nm = std::max(s.peak_nm, tau);
      if (tau >= fraction * limit_nm) saturated = true;
    }
    if (saturated && k + 1 < plan.num_knots()) s.saturated_s += plan.dt;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// timing

std::vector<TimingVariant> PaperTimingVariants(const opt::JumpTask& task,
                                               const std::vector<double>& optimal) {
  int flight = -1;
  for (size_t i = 0; i < task.phases.size(); ++i) {
    if (task.phases[i].stance_feet.empty()) flight = static_cast<int>(i);
  }
  if (flight < 0 || optimal.size() != task.phases.size()) {
    throw std::invalid_argument("PaperTimingVariants: task '" + task.name +
                                "' needs a flight phase and one optimal duration per phase");
  }
  std::vector<double> long_flight = optimal, short_flight = optimal;
  long_flight[flight] = 0.55;
  short_flight[flight] = std::min(0.1, 0.4 * optimal[flight]);
  return {{"optimal", {}},
          {"manual, 550 ms flight (paper)", long_flight},
          {"manual, " + FormatFixed(short_flight[flight] * 1e3, 0) + " ms flight (too short)",
           short_flight}};
}

std::vector<TimingRow> TimingAblation(const opt::JumpTask& task,
                                      const std::vector<TimingVariant>& variants,
                                      const AblationOptions& options) {
  std::vector<TimingRow> rows;
  for (const TimingVariant& variant : variants) {
    TimingRow row;
    row.label = variant.label;
    // Each variant is one Fig. 2 diagram, planned and then run. Its cache records the failed
    // full-body plan, whose torques the row reports (on the caller's cache, if any, so that
    // the optimal row reuses a plan made before).
    JumpSimulationOptions simulation = options.simulation;
    auto cache = std::make_shared<MemoryPlanCache>(simulation.pipeline.plan_cache);
    simulation.pipeline.plan_cache = cache;
    JumpPipelineBlocks blocks;
    if (!variant.durations.empty()) {
      // THE SWAP: the SRB planner becomes one that emits the hand-chosen timings.
      blocks.srb_planner =
          std::make_unique<ManualTimingPlanner>(task, variant.durations, simulation.pipeline.srb);
    }
    JumpSimulation jump(task, simulation, std::move(blocks));
    try {
      row.durations = jump.srb_plan().durations;
      row.srb_status = "ok";
    } catch (const std::runtime_error& e) {
      row.srb_status = std::string("failed: ") + e.what();
      row.durations = variant.durations;
      row.full_body_status = "not run (SRB failed)";
      rows.push_back(std::move(row));
      continue;
    }
    opt::JointPlan plan;
    try {
      plan = jump.joint_plan();
      row.planned = true;
      row.full_body_status = "ok";
    } catch (const std::runtime_error&) {
      if (const std::optional<opt::JointPlan> failed = cache->last_joint_plan()) plan = *failed;
      row.full_body_status = plan.report.status;
    }
    row.full_body_solve_s = plan.report.solve_time_s;
    if (plan.num_knots() > 1) {
      row.rear = PlanTorqueSaturation(plan, options.rear_joints, options.torque_limit_nm,
                                      options.saturation_fraction);
    }
    if (row.planned) {
      const JumpSimulationResult sim = jump.Run();
      row.outcome = sim.outcome;
      row.simulated = true;
      const VectorLog& tau = sim.logs.tau;
      for (int i = 0; i + 1 < tau.num_samples(); ++i) {
        if (row.outcome.touchdown_time_s >= 0.0 && tau.time(i) >= row.outcome.touchdown_time_s) {
          break;
        }
        bool saturated = false;
        for (const int j : options.rear_joints) {
          const double t = std::abs(tau.value(i)[j]);
          row.rear_applied.peak_nm = std::max(row.rear_applied.peak_nm, t);
          if (t >= options.saturation_fraction * options.torque_limit_nm) saturated = true;
        }
        if (saturated) row.rear_applied.saturated_s += tau.time(i + 1) - tau.time(i);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

AblationTable TimingTable(const opt::JumpTask& task, const std::vector<TimingRow>& rows) {
  AblationTable t = NewTable("timing", task,
                             {"timings", "T_i", "SRB", "full body", "solve (s)",
                              "peak rear τ (N·m)", "rear τ at limit (ms)",
                              "closed loop: rear τ at limit (ms)", "closed loop", "COM error (m)"});
  for (const TimingRow& r : rows) {
    t.rows.push_back({r.label, Durations(r.durations), ShortStatus(r.srb_status),
                      r.full_body_status, FormatFixed(r.full_body_solve_s, 1),
                      FormatFixed(r.rear.peak_nm, 1), FormatFixed(r.rear.saturated_s * 1e3, 0),
                      r.simulated ? FormatFixed(r.rear_applied.saturated_s * 1e3, 0) : "-",
                      r.simulated ? Verdict(r.outcome) : "not run (no plan)",
                      r.simulated ? FormatFixed(r.outcome.final_position_error_m, 3) : "-"});
    ordered_json j;
    j["label"] = r.label;
    j["durations_s"] = r.durations;
    j["srb_status"] = r.srb_status;
    j["full_body_status"] = r.full_body_status;
    j["planned"] = r.planned;
    j["full_body_solve_time_s"] = r.full_body_solve_s;
    j["peak_rear_torque_nm"] = r.rear.peak_nm;
    j["rear_torque_saturated_s"] = r.rear.saturated_s;
    j["closed_loop_rear_torque_saturated_s"] = r.rear_applied.saturated_s;
    j["closed_loop_peak_rear_torque_nm"] = r.rear_applied.peak_nm;
    j["closed_loop"] = r.simulated ? JumpOutcomeToJson(r.outcome) : ordered_json();
    t.json["rows"].push_back(j);
  }
  t.notes =
      "Rear τ at limit: plan time with some rear-leg joint at |τ| ≥ 0.99 · 33.5 N·m (the plan's "
      "knots; for a failed solve, of its last iterate); closed loop: the same for the torque the "
      "plant applies, 1 kHz, before touchdown. Manual rows: the SRB problem solved with "
      "each T_i fixed (ManualTimingPlanner in place of SrbPlanner).";
  t.json["notes"] = t.notes;
  return t;
}

// ---------------------------------------------------------------------------------------------
// landing

LandingRow LandingMetrics(const JumpSimulationResult& result, const AblationOptions& options) {
  LandingRow row;
  row.outcome = result.outcome;
  const double touchdown = result.outcome.touchdown_time_s;
  if (touchdown < 0.0) return row;
  const JumpLogs& logs = result.logs;
  const int num_feet = logs.contact_forces.size() / 3;
  const int nq = 7 + (logs.state.size() - 13) / 2;  // floating base: nq = nv + 1
  double settle_from = -1.0;
  for (int i = 0; i < logs.state.num_samples(); ++i) {
    const double t = logs.state.time(i);
    if (t < touchdown) continue;
    const auto x = logs.state.value(i);
    const double tilt = TiltDeg(x);
    row.max_tilt_deg = std::max(row.max_tilt_deg, tilt);
    const double speed = x.segment<3>(nq).norm();  // base linear velocity (base frame)
    const bool settled = tilt <= options.settle_tilt_deg && speed <= options.settle_speed_m_s;
    if (!settled)
      settle_from = -1.0;
    else if (settle_from < 0.0)
      settle_from = t;
    if (i < logs.contact_forces.num_samples()) {
      const auto f = logs.contact_forces.value(i);
      double total = 0.0;
      for (int k = 0; k < num_feet; ++k) {
        total += f[3 * k + 2];
        row.peak_foot_force_n = std::max(row.peak_foot_force_n, f[3 * k + 2]);
      }
      row.peak_normal_force_n = std::max(row.peak_normal_force_n, total);
    }
  }
  row.settle_time_s = settle_from < 0.0 ? -1.0 : settle_from - touchdown;
  return row;
}

std::vector<LandingRow> LandingAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                        const opt::JointPlan& joint_plan,
                                        const AblationOptions& options, double kp, double kd) {
  std::vector<LandingRow> rows;
  {
    LandingRow row =
        LandingMetrics(SimulateJump(task, srb, joint_plan, options.simulation), options);
    row.controller = "landing QP (standard)";
    rows.push_back(row);
  }
  {
    JumpPipelineBlocks blocks;
    // THE SWAP: the landing QP becomes a joint PD holding the landing posture.
    blocks.landing_controller = std::make_unique<PosturePdController>(
        JointStateLayout::FloatingBase(joint_plan.num_joints()), joint_plan.num_feet(), kp, kd);
    LandingRow row = LandingMetrics(
        SimulateJump(task, srb, joint_plan, options.simulation, std::move(blocks)), options);
    row.controller = "joint PD on the final posture (kp " + FormatFixed(kp, 0) + ", kd " +
                     FormatFixed(kd, 1) + ")";
    rows.push_back(row);
  }
  return rows;
}

AblationTable LandingTable(const opt::JumpTask& task, const std::vector<LandingRow>& rows) {
  AblationTable t =
      NewTable("landing", task,
               {"landing controller", "touchdown (s)", "peak Σf_z (N)", "peak foot f_z (N)",
                "max tilt (deg)", "settle (s)", "result", "COM error (m)"});
  for (const LandingRow& r : rows) {
    t.rows.push_back({r.controller, FormatFixed(r.outcome.touchdown_time_s, 3),
                      FormatFixed(r.peak_normal_force_n, 0), FormatFixed(r.peak_foot_force_n, 0),
                      FormatFixed(r.max_tilt_deg, 1),
                      r.settle_time_s < 0.0 ? "not within 1 s" : FormatFixed(r.settle_time_s, 3),
                      Verdict(r.outcome), FormatFixed(r.outcome.final_position_error_m, 3)});
    ordered_json j;
    j["controller"] = r.controller;
    j["peak_normal_force_n"] = r.peak_normal_force_n;
    j["peak_foot_force_n"] = r.peak_foot_force_n;
    j["max_tilt_deg"] = r.max_tilt_deg;
    j["settle_time_s"] = r.settle_time_s;
    j["closed_loop"] = JumpOutcomeToJson(r.outcome);
    t.json["rows"].push_back(j);
  }
  t.notes =
      "After touchdown (the detector's switch): peak forces from the plant's contact forces, "
      "tilt of the trunk's z axis; settle: first time from which tilt ≤ 2° and trunk speed ≤ "
      "1 cm/s hold to the end of the log (touchdown + 1 s).";
  t.json["notes"] = t.notes;
  return t;
}

// ---------------------------------------------------------------------------------------------
// integrator

std::vector<IntegratorRow> IntegratorAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                              const opt::JointPlan& joint_plan,
                                              const AblationOptions& options) {
  std::vector<IntegratorRow> rows;
  // The default first: the row the others are compared with.
  std::vector<PlantIntegrator> kinds{kDefaultPlantIntegrator};
  for (const PlantIntegrator kind : AllPlantIntegrators()) {
    if (kind != kDefaultPlantIntegrator) kinds.push_back(kind);
  }
  for (const PlantIntegrator kind : kinds) {
    JumpSimulationOptions simulation = options.simulation;
    simulation.integrator = kind;  // THE SWAP: the plant's integrator.
    rows.push_back(
        {PlantIntegratorName(kind), SimulateJump(task, srb, joint_plan, simulation).outcome});
  }
  return rows;
}

AblationTable IntegratorTable(const opt::JumpTask& task, const std::vector<IntegratorRow>& rows) {
  AblationTable t = NewTable("integrator", task,
                             {"integrator", "result", "touchdown (s)", "COM error (m)",
                              "yaw error (deg)", "tilt (deg)", "real-time factor"});
  for (const IntegratorRow& r : rows) {
    const JumpOutcome& o = r.outcome;
    t.rows.push_back({r.integrator, Verdict(o), FormatFixed(o.touchdown_time_s, 3),
                      FormatFixed(o.final_position_error_m, 4),
                      FormatFixed(o.final_yaw_error_deg, 2), FormatFixed(o.final_tilt_deg, 2),
                      FormatFixed(o.realtime_factor, 2)});
    ordered_json j;
    j["integrator"] = r.integrator;
    j["closed_loop"] = JumpOutcomeToJson(o);
    t.json["rows"].push_back(j);
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// solver

std::vector<SolverRow> SolverAblation(const opt::JumpTask& task, double knot_scale,
                                      int nlopt_max_evaluations) {
  std::vector<SolverRow> rows;
  opt::SrbTimingOptions options;
  options.knot_scale = knot_scale;
  {
    const opt::SrbPlan plan = opt::SolveSrbTiming(task, options);
    rows.push_back({"Ipopt (MUMPS, exact Hessian)", plan.report, plan.durations});
  }
  {
    opt::SrbTimingOptions nlopt = options;
    nlopt.backend = std::make_shared<opt::NloptSolver>(nlopt::LD_SLSQP);  // THE SWAP
    nlopt.solver = opt::SolverOptions{};  // Ipopt's pass-through names do not apply
    nlopt.solver.tolerance = 1e-6;
    nlopt.solver.constraint_tolerance = 1e-6;
    nlopt.solver.max_iterations = nlopt_max_evaluations;
    nlopt.hessian = opt::HessianMode::kAuto;  // SLSQP builds its own quasi-Newton Hessian
    const opt::SrbPlan plan = opt::SolveSrbTiming(task, nlopt);
    rows.push_back({"NLopt SLSQP", plan.report, plan.durations});
  }
  return rows;
}

AblationTable SolverTable(const opt::JumpTask& task, double knot_scale,
                          const std::vector<SolverRow>& rows) {
  AblationTable t = NewTable(
      "solver", task,
      {"back end", "status", "iterations", "time (s)", "objective", "max violation", "T_i"});
  for (const SolverRow& r : rows) {
    const opt::SrbSolveReport& s = r.report;
    t.rows.push_back({r.backend, s.success ? "ok" : s.backend_status, std::to_string(s.iterations),
                      FormatFixed(s.solve_time_s, 2), FormatFixed(s.objective, 4),
                      FormatFixed(s.max_constraint_violation * 1e6, 3) + "e-6",
                      Durations(r.durations)});
    ordered_json j;
    j["backend"] = r.backend;
    j["success"] = s.success;
    j["status"] = s.backend_status;
    j["iterations"] = s.iterations;
    j["solve_time_s"] = s.solve_time_s;
    j["objective"] = s.objective;
    j["max_constraint_violation"] = s.max_constraint_violation;
    j["num_variables"] = s.num_variables;
    j["num_constraints"] = s.num_constraints;
    j["durations_s"] = r.durations;
    t.json["rows"].push_back(j);
  }
  t.notes = "SRB timing problem (2) at knot scale " + FormatFixed(knot_scale, 2) + " (" +
            (rows.empty() ? std::string("?")
                          : std::to_string(rows[0].report.num_variables) + " variables, " +
                                std::to_string(rows[0].report.num_constraints) + " constraints") +
            "); NLopt counts objective evaluations as iterations.";
  t.json["knot_scale"] = knot_scale;
  t.json["notes"] = t.notes;
  return t;
}

// ---------------------------------------------------------------------------------------------
// plant

std::unique_ptr<MultibodyPlant> MakeHeavierA1Plant(const opt::JumpTask& task, double mass_factor,
                                                   MultibodyPlantConfig config) {
  multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath());
  const auto it = std::find(model.body_name.begin(), model.body_name.end(), "trunk");
  if (it == model.body_name.end()) {
    throw std::invalid_argument("MakeHeavierA1Plant: the model has no body 'trunk'");
  }
  multibody::SpatialInertia& trunk = model.inertia[it - model.body_name.begin()];
  const double added = (mass_factor - 1.0) * model.TotalMass();
  const double scale = (trunk.mass() + added) / trunk.mass();
  if (!(scale > 0.0)) {
    throw std::invalid_argument("MakeHeavierA1Plant: mass factor " + FormatFixed(mass_factor, 3) +
                                " would leave the trunk without mass");
  }
  // Mass, first moment and rotational inertia scale together: the same COM, a denser trunk.
  trunk = multibody::SpatialInertia(trunk.mass() * scale, trunk.first_moment() * scale,
                                    trunk.rotational() * scale);
  return std::make_unique<MultibodyPlant>(std::move(model), opt::TaskTerrain(task),
                                          std::move(config));
}

std::vector<PlantRow> PlantAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                    const opt::JointPlan& joint_plan,
                                    const AblationOptions& options) {
  const MultibodyPlantConfig& nominal = options.simulation.pipeline.plant;
  const auto run = [&](std::string label, std::unique_ptr<MultibodyPlant> plant) {
    JumpPipelineBlocks blocks;
    blocks.plant = std::move(plant);  // THE SWAP: the plant block.
    return PlantRow{
        std::move(label),
        SimulateJump(task, srb, joint_plan, options.simulation, std::move(blocks)).outcome};
  };
  std::vector<PlantRow> rows;
  rows.push_back(
      run("nominal (friction " + FormatFixed(nominal.contact.friction_coefficient, 2) + ")",
          MakeA1Plant(opt::TaskTerrain(task), nominal)));
  rows.push_back(run("mass +10 % (in the trunk)", MakeHeavierA1Plant(task, 1.1, nominal)));
  for (const double mu : {0.4, 1.0}) {
    MultibodyPlantConfig config = nominal;
    config.contact.friction_coefficient = mu;
    rows.push_back(
        run("friction " + FormatFixed(mu, 1), MakeA1Plant(opt::TaskTerrain(task), config)));
  }
  return rows;
}

AblationTable PlantTable(const opt::JumpTask& task, const std::vector<PlantRow>& rows) {
  AblationTable t =
      NewTable("plant", task,
               {"plant", "result", "touchdown (s)", "COM error (m)", "yaw error (deg)",
                "max tilt after landing (deg)", "peak applied τ (N·m)"});
  for (const PlantRow& r : rows) {
    const JumpOutcome& o = r.outcome;
    t.rows.push_back(
        {r.plant, Verdict(o), FormatFixed(o.touchdown_time_s, 3),
         FormatFixed(o.final_position_error_m, 3), FormatFixed(o.final_yaw_error_deg, 1),
         FormatFixed(o.max_tilt_after_landing_deg, 1), FormatFixed(o.max_torque_nm, 1)});
    ordered_json j;
    j["plant"] = r.plant;
    j["closed_loop"] = JumpOutcomeToJson(o);
    t.json["rows"].push_back(j);
  }
  t.notes =
      "The plans are the nominal model's; only the plant block changes. Mass +10 %: the trunk's "
      "spatial inertia scaled so the robot's total mass is 1.1 × the URDF's (a payload at the "
      "trunk's COM); the controllers keep the nominal model.";
  t.json["notes"] = t.notes;
  return t;
}

// ---------------------------------------------------------------------------------------------
// model

std::vector<ModelRow> ModelAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                    const opt::JointPlan& joint_plan_full_body,
                                    const AblationOptions& options) {
  const JumpPipelineOptions& pipeline_options = options.simulation.pipeline;
  const double target_yaw =
      TaskLandingSetpoint(task, pipeline_options.landing.setpoint.height).yaw * kDeg;
  std::vector<int> all_joints(joint_plan_full_body.num_joints());
  for (int j = 0; j < joint_plan_full_body.num_joints(); ++j) all_joints[j] = j;
  const auto run = [&](ModelRow row, const opt::JointPlan& plan, JumpSimulation* jump) {
    row.planned = true;
    row.status = "ok";
    row.target_yaw_deg = target_yaw;
    row.plan_final_yaw_deg = YawDeg(plan.q.col(plan.num_knots() - 1));
    row.torque = PlanTorqueSaturation(plan, all_joints, options.torque_limit_nm,
                                      options.saturation_fraction);
    const JumpSimulationResult sim = jump->Run();
    row.simulated = true;
    row.outcome = sim.outcome;
    const VectorLog& state = sim.logs.state;
    if (state.num_samples() > 0) {
      row.closed_loop_final_yaw_deg = YawDeg(state.value(state.num_samples() - 1));
      row.touchdown_yaw_deg = row.closed_loop_final_yaw_deg;
      for (int i = 0; i < state.num_samples() && row.outcome.touchdown_time_s >= 0.0; ++i) {
        if (state.time(i) >= row.outcome.touchdown_time_s) {
          row.touchdown_yaw_deg = YawDeg(state.value(i));
          break;
        }
      }
    }
    row.touchdown_yaw_error_deg =
        std::abs(std::remainder(row.touchdown_yaw_deg - target_yaw, 360.0));
    return row;
  };

  std::vector<ModelRow> rows;
  ModelRow full_body;
  full_body.planner = "full-body TO (standard)";
  {
    JumpPipelineBlocks blocks;
    blocks.srb_planner = std::make_unique<ConstantValueSource<opt::SrbPlan>>(srb, "srb_plan");
    blocks.full_body_planner =
        std::make_unique<ConstantValueSource<opt::JointPlan>>(joint_plan_full_body, "joint_plan");
    JumpSimulation jump(task, options.simulation, std::move(blocks));
    rows.push_back(run(full_body, joint_plan_full_body, &jump));
  }

  ModelRow baseline;
  baseline.planner = "SRB + full-body kinematics (ref. [9])";
  baseline.kinematics_baseline = true;
  baseline.target_yaw_deg = target_yaw;
  const multibody::Model& model = pipeline_options.model ? *pipeline_options.model : a1::A1Model();
  const SrbKinematicsPlannerOptions baseline_options =
      SrbKinematicsPlannerOptions::FromFullBody(pipeline_options.full_body);
  JumpPipelineBlocks blocks;
  blocks.srb_planner = std::make_unique<ConstantValueSource<opt::SrbPlan>>(srb, "srb_plan");
  // THE SWAP: the full-body planner becomes SRB + joint-space kinematics (no torque variables).
  blocks.full_body_planner = std::make_unique<SrbKinematicsPlanner>(model, task, baseline_options);
  JumpSimulation jump(task, options.simulation, std::move(blocks));
  opt::JointPlan plan;
  try {
    plan = jump.joint_plan();
    // The block's push-off allowance, from the same (deterministic) function it runs.
    SrbKinematicsReport report;
    PlanSrbKinematics(model, task, srb, baseline_options,
                      jump.pipeline().full_body_planner->get_name(), &report);
    baseline.early_lift_off_knots = report.early_lift_off_knots;
    baseline.max_lift_off_deficit_m = report.max_lift_off_deficit_m;
  } catch (const std::runtime_error& e) {
    baseline.status = std::string("no plan: ") + e.what();
    rows.push_back(baseline);
    return rows;
  }
  rows.push_back(run(std::move(baseline), plan, &jump));
  return rows;
}

AblationTable ModelTable(const opt::JumpTask& task, const std::vector<ModelRow>& rows) {
  AblationTable t = NewTable("model", task,
                             {"planner", "plan", "target yaw (deg)", "plan's final yaw (deg)",
                              "closed loop: yaw at touchdown (deg)", "yaw error at touchdown (deg)",
                              "final yaw (deg)", "final yaw error (deg)", "COM error (m)",
                              "peak plan τ (N·m)", "early lift-off (knots, max mm)", "result"});
  for (const ModelRow& r : rows) {
    const JumpOutcome& o = r.outcome;
    const std::string none = "-";
    const bool touched = r.simulated && o.touchdown_time_s >= 0.0;  // else no yaw at touchdown
    const std::string lift_off = std::to_string(r.early_lift_off_knots) + ", " +
                                 FormatFixed(r.max_lift_off_deficit_m * 1e3, 0);
    t.rows.push_back({r.planner, r.planned ? "ok" : ShortStatus(r.status),
                      FormatFixed(r.target_yaw_deg, 1),
                      r.planned ? FormatFixed(r.plan_final_yaw_deg, 1) : none,
                      touched ? FormatFixed(r.touchdown_yaw_deg, 1) : none,
                      touched ? FormatFixed(r.touchdown_yaw_error_deg, 1) : none,
                      r.simulated ? FormatFixed(r.closed_loop_final_yaw_deg, 1) : none,
                      r.simulated ? FormatFixed(o.final_yaw_error_deg, 1) : none,
                      r.simulated ? FormatFixed(o.final_position_error_m, 3) : none,
                      r.planned ? FormatFixed(r.torque.peak_nm, 1) : none,
                      r.planned && r.kinematics_baseline ? lift_off : none,
                      r.simulated ? Verdict(o) : "not run (no plan)"});
    ordered_json j;
    j["planner"] = r.planner;
    j["status"] = r.status;
    j["planned"] = r.planned;
    j["target_yaw_deg"] = r.target_yaw_deg;
    j["plan_final_yaw_deg"] = r.plan_final_yaw_deg;
    j["peak_plan_torque_nm"] = r.torque.peak_nm;
    j["plan_torque_saturated_s"] = r.torque.saturated_s;
    j["kinematics_baseline"] = r.kinematics_baseline;
    j["early_lift_off_knots"] = r.early_lift_off_knots;
    j["max_lift_off_deficit_m"] = r.max_lift_off_deficit_m;
    j["touchdown_yaw_deg"] = r.touchdown_yaw_deg;
    j["touchdown_yaw_error_deg"] = r.touchdown_yaw_error_deg;
    j["closed_loop_final_yaw_deg"] = r.closed_loop_final_yaw_deg;
    j["closed_loop"] = r.simulated ? JumpOutcomeToJson(o) : ordered_json();
    t.json["rows"].push_back(j);
  }
  t.notes =
      "The same SRB plan into both planners; the baseline (SrbKinematicsPlanner in place of "
      "FullBodyPlanner) keeps the stance feet on their contact points by leg inverse kinematics, "
      "moves the flight legs to the landing posture, and takes τ = −Jᵀ Rᵀ f from the SRB forces "
      "(no torque optimization, the legs' inertia neglected). Yaw: world-z heading of the trunk. "
      "At touchdown (the detector's switch) it is the turn the jump delivered; the final heading "
      "(touchdown + 1 s) is the landing QP's, which servoes the heading to the target with the "
      "feet down. Early lift-off: the baseline's stance knots in the push-off window "
      "(SrbKinematicsPlannerOptions::lift_off_window) whose foot its leg could not reach at full "
      "extension, and the largest shortfall.";
  t.json["notes"] = t.notes;
  return t;
}

}  // namespace caper::ablation
