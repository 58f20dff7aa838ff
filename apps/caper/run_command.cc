#include "apps/caper/run_command.h"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "apps/caper/option_checks.h"
#include "apps/run_folder/jump_run.h"
#include "optimization/jump_task/jump_task_validator.h"
#include "report/report.h"

namespace caper::cli {
namespace {

struct RunArguments {
  std::string task;
  std::string out;
  bool json = false;
  bool no_cache = false;
  double dt = 0.0;  // 0: the task's full_body.dt
  double knot_scale = 1.0;
  double max_solve_time = 600.0;
  bool no_report = false;
};

// The report of a run folder (report.html and PNGs). A failure to write it (a full disk, no
// gnuplot) is said, and makes the command fail (exit 1) once the rest of the folder is written;
// false then.
bool WriteRunReport(const std::string& dir, bool quiet) {
  try {
    const report::ReportResult r = report::WriteReport(dir);
    if (!quiet) std::cout << "report: " << r.html_path << "\n";
    return true;
  } catch (const std::exception& e) {
    std::cerr << "caper: the report was not written: " << e.what() << "\n";
    return false;
  }
}

void AddPlanningOptions(CLI::App* command, RunArguments* a) {
  command->add_option("task", a->task, "A built-in task name (see `caper tasks`) or a YAML file")
      ->required();
  command->add_option("--out", a->out, "Output folder (default: out/TASK)");
  command->add_flag("--json", a->json, "Print the summary as JSON");
  command->add_flag("--no-cache", a->no_cache, "Solve again even if the folder's plans match");
  command
      ->add_option("--dt", a->dt,
                   "Full-body knot step in seconds for every phase (default 0: the task's)")
      ->check(KnotStepValidator());
  command->add_option("--knot-scale", a->knot_scale, "Scale the SRB knots per phase")
      ->check(FiniteRange(0.01, 10.0));
  command
      ->add_option("--max-solve-time", a->max_solve_time,
                   "Wall-time limit of the full-body solve in seconds (default 600)")
      ->check(FiniteRange(0.001, 1e6));
  command->add_flag("--no-report", a->no_report, "Do not write report.html and the PNGs");
}

JumpRunOptions ToOptions(const RunArguments& a, const opt::JumpTask& task) {
  JumpRunOptions o;
  o.out_dir = a.out.empty() ? "out/" + task.name : a.out;
  o.dt = a.dt;
  o.knot_scale = a.knot_scale;
  o.use_cache = !a.no_cache;
  o.progress = isatty(STDERR_FILENO) != 0;
  o.full_body_max_wall_time_s = a.max_solve_time;
  return o;
}

void PrintPlans(const JumpPlans& plans) {
  const opt::SrbPlan& srb = plans.srb;
  std::cout << "SRB timing: " << (srb.ok() ? "ok" : srb.report.backend_status) << ", "
            << srb.report.solve_time_s << " s, timings";
  for (const double t : srb.durations) std::cout << " " << t;
  std::cout << " s" << (srb.report.from_cache ? " (saved plan)" : "") << "\n";
  if (plans.full_body_ran()) {
    const opt::JointPlan& plan = plans.joint_plan;
    const opt::FullBodySolveReport& r = plan.report;
    std::cout << "full body: " << r.status << ", " << r.solve_time_s << " s, " << r.iterations
              << " iterations, max torque " << plan.joint_torques.cwiseAbs().maxCoeff()
              << " N·m, max joint speed "
              << plan.v.bottomRows(plan.num_joints()).cwiseAbs().maxCoeff() << " rad/s"
              << (r.from_cache ? " (saved plan)" : "") << "\n";
  }
}

void PrintOutcome(const JumpOutcome& o) {
  std::cout << "closed loop: " << (o.success ? "success" : "FAILED: " + o.failure) << "; touchdown "
            << o.touchdown_time_s << " s, COM error " << o.final_position_error_m
            << " m, yaw error " << o.final_yaw_error_deg << " deg, max tilt after landing "
            << o.max_tilt_after_landing_deg << " deg, " << o.realtime_factor << "x real time\n";
}

int Run(const RunArguments& a, bool simulate) {
  const opt::JumpTask task = LoadTaskOrThrow(a.task);
  const JumpRunOptions options = ToOptions(a, task);
  MakeRunDirectory(options.out_dir);
  const JumpRun run = RunJump(task, options, simulate);
  const JumpPlans& plans = run.plans;
  nlohmann::ordered_json simulation;
  bool success = plans.ok();
  if (run.simulation) {
    WriteSimulationLogs(options.out_dir, plans.srb, *run.simulation);
    simulation = JumpOutcomeToJson(run.simulation->outcome);
    success = run.simulation->outcome.success;
    if (!a.json) PrintOutcome(run.simulation->outcome);
  }
  const nlohmann::ordered_json summary = WriteSummary(options.out_dir, task, plans, simulation);
  const bool reported = a.no_report || WriteRunReport(options.out_dir, a.json);
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    PrintPlans(plans);
    std::cout << "results in " << options.out_dir << "/ (summary.json, CSV logs, plans)\n";
  }
  if (!plans.ok()) std::cerr << "caper: " << plans.failure << "\n";
  return success && reported ? 0 : 1;
}

struct SimulateArguments {
  std::string dir;
  bool json = false;
  double friction = -1.0;
  std::string integrator;
  bool landing_posture = false;
};

int Simulate(const SimulateArguments& a) {
  opt::JumpTask task;
  const JumpPlans plans = LoadJumpPlans(a.dir, &task);
  LockRunDirectory(a.dir);  // it rewrites the folder's logs, summary and report
  JumpSimulationOptions options;
  if (a.friction > 0.0) options.pipeline.plant.contact.friction_coefficient = a.friction;
  options.pipeline.predict_landing_posture = a.landing_posture;
  if (!a.integrator.empty()) {
    bool found = false;
    for (const PlantIntegrator kind : AllPlantIntegrators()) {
      if (PlantIntegratorName(kind) == a.integrator) {
        options.integrator = kind;
        found = true;
      }
    }
    if (!found) throw BadInput("--integrator: unknown integrator '" + a.integrator + "'");
  }
  const JumpSimulationResult result = SimulateJump(task, plans.srb, plans.joint_plan, options);
  WriteSimulationLogs(a.dir, plans.srb, result);
  const nlohmann::ordered_json summary =
      WriteSummary(a.dir, task, plans, JumpOutcomeToJson(result.outcome));
  const bool reported = WriteRunReport(a.dir, a.json);
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    PrintOutcome(result.outcome);
  }
  return result.outcome.success && reported ? 0 : 1;
}

void Exit(int code) {
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "run", "Plan, optimize and simulate a jump (the whole pipeline), writing a run folder");
  AddPlanningOptions(command, a.get());
  command->callback([a]() { Exit(RunGuarded("run", [&] { return Run(*a, true); })); });
}

void AddOptimizeCommand(CLI::App& app) {
  auto a = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "optimize", "Run both trajectory optimizations for a jump (no simulation)");
  AddPlanningOptions(command, a.get());
  command->callback([a]() { Exit(RunGuarded("optimize", [&] { return Run(*a, false); })); });
}

void AddSimulateCommand(CLI::App& app) {
  auto a = std::make_shared<SimulateArguments>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Run the closed loop again on the plans saved in a run folder");
  command->add_option("dir", a->dir, "A run folder written by `caper run` or `caper optimize`")
      ->required();
  command->add_flag("--json", a->json, "Print the summary as JSON");
  command->add_option("--friction", a->friction, "Ground friction coefficient of the plant")
      ->check(FiniteRange(1e-3, 100.0));
  std::string names;
  for (const PlantIntegrator kind : AllPlantIntegrators()) {
    names += (names.empty() ? "" : ", ") + PlantIntegratorName(kind) +
             (kind == kDefaultPlantIntegrator ? " (default)" : "");
  }
  command->add_option("--integrator", a->integrator, "Plant integrator: " + names);
  command->add_flag("--landing-posture", a->landing_posture,
                    "Move the landing posture to the touchdown predicted from the flight");
  command->callback([a]() { Exit(RunGuarded("simulate", [&] { return Simulate(*a); })); });
}

}  // namespace caper::cli
