#include "apps/caper/ablate_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "apps/ablation/ablation.h"
#include "apps/caper/option_checks.h"
#include "apps/caper/run_command.h"
#include "apps/run_folder/jump_run.h"
#include "framework/common/atomic_file.h"
#include "optimization/srb_timing/solve_srb_timing.h"

namespace caper::cli {
namespace {

struct AblateArguments {
  std::string kind;
  std::string task;
  std::string out;
  double knot_scale = 1.0;
  double dt = 0.0;  // 0: the task's full_body.dt
  double max_solve_time = 600.0;
  bool no_cache = false;
  bool json = false;
};

// Default task per ablation: the paper's jump for its comparison where it runs in closed loop,
// else the lateral jump (the paper's shortest jump to plan, and it lands).
std::string DefaultTask(const std::string& kind) {
  if (kind == "timing") return "forward_jump";
  if (kind == "model") return "spin_jump_90";
  return "lateral_jump";
}

JumpRunOptions ToJumpRunOptions(const AblateArguments& a) {
  JumpRunOptions o;
  o.out_dir = a.out + "/plan";
  o.dt = a.dt;
  o.knot_scale = a.knot_scale;
  o.use_cache = !a.no_cache;
  o.full_body_max_wall_time_s = a.max_solve_time;
  return o;
}

int Ablate(const AblateArguments& a) {
  const opt::JumpTask task = LoadTaskOrThrow(a.task.empty() ? DefaultTask(a.kind) : a.task);
  AblateArguments args = a;
  if (args.out.empty()) args.out = "out/ablate_" + a.kind + "_" + task.name;
  MakeRunDirectory(args.out);

  ablation::AblationOptions options;
  options.simulation.pipeline.srb.knot_scale = args.knot_scale;
  options.simulation.pipeline.full_body.full_body.dt = args.dt;
  options.simulation.pipeline.full_body.full_body.solver.max_wall_time_s = args.max_solve_time;

  ablation::AblationTable table;
  if (a.kind == "solver") {
    table = ablation::SolverTable(task, args.knot_scale,
                                  ablation::SolverAblation(task, args.knot_scale));
  } else if (a.kind == "timing") {
    // Only the optimal timings are needed up front: the optimal row's full-body solve is one of
    // the ablation's rows (a failure there is reported in the table, not an exit). The SRB plan
    // is made by the pipeline's planner into a cache the optimal row then reads.
    options.simulation.pipeline.plan_cache = std::make_shared<MemoryPlanCache>();
    opt::SrbPlan srb;
    try {
      srb = JumpSimulation(task, options.simulation).srb_plan();
    } catch (const std::runtime_error& e) {
      std::cerr << "caper ablate: " << e.what() << "\n";
      return 1;
    }
    table = ablation::TimingTable(
        task, ablation::TimingAblation(task, ablation::PaperTimingVariants(task, srb.durations),
                                       options));
  } else {
    const JumpRunOptions plan_options = ToJumpRunOptions(args);
    MakeRunDirectory(plan_options.out_dir);
    const JumpPlans plans = RunJump(task, plan_options, /*simulate=*/false).plans;
    if (!plans.ok()) {
      std::cerr << "caper ablate: the standard plan of '" << task.name
                << "' failed: " << plans.failure << "; see " << args.out << "/plan\n";
      return 1;
    }
    if (a.kind == "landing") {
      table = ablation::LandingTable(
          task, ablation::LandingAblation(task, plans.srb, plans.joint_plan, options));
    } else if (a.kind == "model") {
      table = ablation::ModelTable(
          task, ablation::ModelAblation(task, plans.srb, plans.joint_plan, options));
    } else if (a.kind == "integrator") {
      table = ablation::IntegratorTable(
          task, ablation::IntegratorAblation(task, plans.srb, plans.joint_plan, options));
    } else {
      table = ablation::PlantTable(
          task, ablation::PlantAblation(task, plans.srb, plans.joint_plan, options));
    }
  }
  table.json["knot_scale"] = args.knot_scale;
  table.json["dt_s"] = args.dt > 0.0 ? args.dt : task.full_body.dt;
  const std::string markdown = ablation::ToMarkdown(table);
  WriteFileAtomically(args.out + "/ablation.json", table.json.dump(2) + "\n");
  WriteFileAtomically(args.out + "/ablation.md", markdown);
  if (a.json) {
    std::cout << table.json.dump(2) << "\n";
  } else {
    std::cout << markdown << "results in " << args.out << "/ (ablation.json, ablation.md)\n";
  }
  return 0;
}

}  // namespace

void AddAblateCommand(CLI::App& app) {
  auto a = std::make_shared<AblateArguments>();
  CLI::App* command = app.add_subcommand(
      "ablate", "Run one ablation (the jump pipeline with one block swapped) and print its table");
  command->add_option("ablation", a->kind, "timing, model, landing, integrator, solver or plant")
      ->required();
  command->add_option("task", a->task,
                      "A built-in task name or a YAML file (default per ablation)");
  command->add_option("--out", a->out, "Output folder (default: out/ablate_ABLATION_TASK)");
  command->add_option("--knot-scale", a->knot_scale, "Scale the SRB knots per phase")
      ->check(FiniteRange(0.01, 10.0));
  command
      ->add_option("--dt", a->dt,
                   "Full-body knot step in seconds for every phase (default 0: the task's)")
      ->check(KnotStepValidator());
  command
      ->add_option("--max-solve-time", a->max_solve_time,
                   "Wall-time limit of each full-body solve in seconds (default 600)")
      ->check(FiniteRange(0.001, 1e6));
  command->add_flag("--no-cache", a->no_cache, "Solve the standard plan again");
  command->add_flag("--json", a->json, "Print the table as JSON");
  command->callback([a]() {
    const int code = RunGuarded("ablate", [&] {
      const std::string& k = a->kind;
      if (k != "timing" && k != "model" && k != "landing" && k != "integrator" && k != "solver" &&
          k != "plant") {
        throw BadInput("ablation: unknown ablation '" + k +
                       "' (timing, model, landing, integrator, solver, plant)");
      }
      if (!(a->knot_scale > 0.0)) throw BadInput("--knot-scale: must be positive");
      if (!(a->max_solve_time > 0.0)) throw BadInput("--max-solve-time: must be positive");
      return Ablate(*a);
    });
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace caper::cli
