#include "apps/caper/robust_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/caper/option_checks.h"
#include "apps/caper/run_command.h"
#include "apps/robust/robust_run.h"
#include "apps/run_folder/jump_run.h"

namespace caper::cli {
namespace {

struct RobustArguments {
  std::string task;
  int trials = 100;
  long long seed = 1;
  int jobs = 0;
  std::string perturbations;
  std::string plans;
  std::string out;
  bool json = false;
  bool no_cache = false;
  double knot_scale = 1.0;
  double dt = 0.0;
  double max_solve_time = 600.0;
  bool landing_posture = false;
};

int Run(const RobustArguments& a) {
  opt::JumpTask task;
  std::optional<JumpPlans> given;
  if (!a.plans.empty()) {
    given = LoadJumpPlans(a.plans, &task);
    if (!a.task.empty()) throw BadInput("give a TASK or --plans DIR, not both");
  } else if (a.task.empty()) {
    throw BadInput("a TASK (or --plans DIR) is required");
  } else {
    task = LoadTaskOrThrow(a.task);
  }
  robust::RobustOptions options;
  options.given_plans = given;
  options.trials = a.trials;
  options.seed = static_cast<std::uint64_t>(a.seed);
  options.jobs = a.jobs;
  if (!a.perturbations.empty()) {
    try {
      options.ranges = robust::LoadPerturbations(a.perturbations);
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    }
  }
  const std::string dir = a.out.empty() ? "out/robust_" + task.name : a.out;
  options.run.out_dir = dir + "/plan";
  options.run.use_cache = !a.no_cache;
  options.run.knot_scale = a.knot_scale;
  options.run.dt = a.dt;
  options.run.full_body_max_wall_time_s = a.max_solve_time;
  options.run.progress = isatty(STDERR_FILENO) != 0;
  options.run.simulation.pipeline.predict_landing_posture = a.landing_posture;
  const robust::RobustResult result = robust::RunRobust(task, options);
  if (!result.plans.ok()) {
    std::cerr << "caper robust: " << result.plans.failure << "\n";
    return 1;
  }
  const nlohmann::ordered_json json = robust::WriteRobustFolder(dir, task, result, options);
  if (a.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    const auto ci = json["success_rate_ci95"];
    std::printf("%s: %d of %d trials landed (%.1f %%, 95 %% interval %.1f-%.1f %%)\n",
                task.name.c_str(), result.successes, a.trials,
                100.0 * json["success_rate"].get<double>(), 100.0 * ci[0].get<double>(),
                100.0 * ci[1].get<double>());
    for (const auto& [reason, count] : result.failures) {
      std::printf("  %s: %d\n", reason.c_str(), count);
    }
    double simulated_s = 0.0;
    for (const robust::TrialResult& t : result.trials) simulated_s += t.outcome.simulated_time_s;
    std::printf(
        "median COM error %.3f m; %d trials (%.0f s simulated) in %.1f s on %d threads, %.1fx "
        "real time per thread\n",
        result.final_position_error_m.median, a.trials, simulated_s, result.wall_time_s,
        result.jobs, simulated_s / (result.wall_time_s * result.jobs));
    std::printf("results in %s/ (robust.json, trials.csv, report.html, worst/)\n", dir.c_str());
  }
  int errors = 0;
  for (const robust::TrialResult& t : result.trials) errors += t.error.empty() ? 0 : 1;
  if (errors > 0) {
    std::cerr << "caper robust: " << errors << " trial(s) could not run; see trials.csv\n";
    return 1;
  }
  return 0;
}

}  // namespace

void AddRobustCommand(CLI::App& app) {
  auto a = std::make_shared<RobustArguments>();
  CLI::App* command = app.add_subcommand(
      "robust", "Run a jump's closed loop under random perturbations (Monte Carlo)");
  command->add_option("task", a->task, "A built-in task name (see `caper tasks`) or a YAML file");
  command->add_option("--plans", a->plans,
                      "A run folder whose saved plans to try (instead of planning TASK)");
  command->add_option("--trials", a->trials, "Number of trials (default 100)")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--seed", a->seed, "Seed of the trials' draws (default 1)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--jobs", a->jobs, "Threads (default: every core)")
      ->check(CLI::Range(1, 1024));
  command->add_option("--perturbations", a->perturbations,
                      "A YAML file of perturbation ranges (default: the built-in ones)");
  command->add_option("--out", a->out, "Output folder (default: out/robust_TASK)");
  command->add_flag("--json", a->json, "Print robust.json");
  command->add_flag("--no-cache", a->no_cache, "Plan again even if the folder's plans match");
  command->add_flag("--landing-posture", a->landing_posture,
                    "Move the landing posture to the touchdown predicted from the flight");
  command->add_option("--knot-scale", a->knot_scale, "Scale the SRB knots per phase")
      ->check(FiniteRange(0.01, 10.0));
  command
      ->add_option("--dt", a->dt,
                   "Full-body knot step in seconds for every phase (default 0: the task's)")
      ->check(KnotStepValidator());
  command
      ->add_option("--max-solve-time", a->max_solve_time,
                   "Wall-time limit of the full-body solve in seconds (default 600)")
      ->check(FiniteRange(0.001, 1e6));
  command->callback([a]() {
    const int code = RunGuarded("robust", [&] { return Run(*a); });
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace caper::cli
