#include "apps/caper/plan_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/caper/option_checks.h"
#include "apps/run_folder/jump_run.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"

namespace caper::cli {
namespace {

struct PlanOptions {
  std::string task;
  bool json = false;
  bool limited_memory = false;
  double knot_scale = 1.0;
};

// "ok" for a plan that may be used, else why not: the solver's status ("infeasible", ...), or
// for a converged solve the check that failed.
std::string StatusWord(const opt::SrbSolveReport& r) {
  if (r.success) return "ok";
  const bool converged =
      r.status == opt::SolverStatus::kSolved || r.status == opt::SolverStatus::kAcceptable;
  if (!converged) return opt::ToString(r.status);
  return r.so3_ok ? "constraint_violation" : "so3_check_failed";
}

int Run(const PlanOptions& options) {
  const opt::JumpTask task = LoadTaskOrThrow(options.task);
  opt::SrbTimingOptions srb;
  srb.knot_scale = options.knot_scale;
  if (options.limited_memory) srb.hessian = opt::HessianMode::kLimitedMemory;
  // Progress on one updating line, only for a person watching a terminal.
  const bool show_progress = isatty(STDERR_FILENO) != 0;
  if (show_progress) {
    srb.solver.iteration_callback = [](const opt::IterationInfo& info) {
      std::fprintf(stderr, "\rSRB timing: iteration %4d  objective %12.6g  infeasibility %9.3g",
                   info.iteration, info.objective, info.primal_infeasibility);
      return true;
    };
  }
  const opt::SrbPlan plan = opt::SolveSrbTiming(task, srb);
  if (show_progress) std::fprintf(stderr, "\n");

  const opt::SrbSolveReport& r = plan.report;
  if (options.json) {
    nlohmann::ordered_json out;
    out["task"] = task.name;
    out["status"] = StatusWord(r);
    out["backend_status"] = r.backend_status;
    out["success"] = r.success;
    out["timings_s"] = plan.durations;
    out["total_time_s"] = plan.total_time();
    out["solve_time_s"] = r.solve_time_s;
    out["iterations"] = r.iterations;
    out["max_so3_error"] = r.max_so3_error;
    out["max_constraint_violation"] = r.max_constraint_violation;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "task " << task.name << ": " << (r.success ? "solved" : "FAILED") << " ("
              << r.backend_status << ") in " << r.solve_time_s << " s, " << r.iterations
              << " iterations\n";
    for (size_t i = 0; i < plan.durations.size(); ++i) {
      std::cout << "  " << plan.phase_names[i] << ": " << plan.durations[i] << " s\n";
    }
    std::cout << "  total: " << plan.total_time() << " s; max constraint violation "
              << r.max_constraint_violation << ", max SO(3) error " << r.max_so3_error << "\n";
  }
  if (!r.success) {
    std::cerr << "caper plan: " << task.name
              << ": the SRB timing optimization failed: " << r.backend_status << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void AddPlanCommand(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command =
      app.add_subcommand("plan", "Solve the SRB contact-timing optimization for a task");
  command
      ->add_option("task", options->task, "A built-in task name (see `caper tasks`) or a YAML file")
      ->required();
  command->add_flag("--json", options->json, "Print a JSON summary");
  command->add_flag("--limited-memory", options->limited_memory,
                    "Use Ipopt's L-BFGS instead of the exact Hessian");
  command->add_option("--knot-scale", options->knot_scale, "Scale every phase's knot count")
      ->check(FiniteRange(0.01, 10.0));
  command->callback([options]() {
    const int code = RunGuarded("plan", [&] { return Run(*options); });
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace caper::cli
