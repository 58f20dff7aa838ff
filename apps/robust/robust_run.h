#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/robust/perturbations.h"
#include "apps/robust/robust_trial.h"
#include "apps/run_folder/jump_run.h"

namespace caper::robust {

struct RobustOptions {
  int trials = 100;
  std::uint64_t seed = 1;
  int jobs = 0;  ///< threads (0: every core the process may use)
  PerturbationRanges ranges;
  /// Planning (the run folder DIR/plan is the planners' cache), the pipeline and the success
  /// criteria of every trial.
  cli::JumpRunOptions run;
  /// Plans to try instead of planning (a run folder's, `caper robust --plans DIR`): the trials
  /// then run them as they are, whatever made them.
  std::optional<cli::JumpPlans> given_plans;
};

struct TrialResult {
  TrialDraw draw;
  JumpOutcome outcome;
  std::string error;  ///< "" or what a trial threw (a bug, not a failed landing)
};

/// Median, 90th percentile and maximum (linear interpolation between order statistics).
struct Spread {
  double median = 0.0;
  double p90 = 0.0;
  double max = 0.0;
};
Spread SpreadOf(std::vector<double> values);

/// The Wilson score interval of `successes` in `trials` at 95 % (z = 1.96): [lo, hi].
std::pair<double, double> WilsonInterval(int successes, int trials);

struct RobustResult {
  std::string task;
  cli::JumpPlans plans;
  std::vector<TrialResult> trials;  ///< in trial order
  int successes = 0;
  std::map<std::string, int> failures;  ///< reason → count
  Spread final_position_error_m;
  Spread max_tilt_after_landing_deg;
  int worst = -1;  ///< the failed trial furthest from its target, else the furthest (-1: none)
  double wall_time_s = 0.0;
  int jobs = 1;
};

/// Plans `task` once (the pipeline's planners, with options.run.out_dir as their cache), then
/// runs options.trials closed-loop trials on options.jobs threads, trial i in the world
/// DrawTrial(ranges, seed, i): the results depend on the seed, never on the thread count.
/// A failed plan is returned with result.plans.failure set and no trials.
RobustResult RunRobust(const opt::JumpTask& task, const RobustOptions& options);

/// robust.json: task, trials, seed, successes, success_rate, success_rate_ci95, failures,
/// final_position_error_m and max_tilt_after_landing_deg ({median, p90, max}), perturbations;
/// nothing that depends on the machine or the thread count.
nlohmann::ordered_json RobustJson(const RobustResult& result, const RobustOptions& options);

/// Writes DIR/robust.json, DIR/trials.csv (one row per trial: every drawn value and the
/// outcome), the worst trial's run folder DIR/worst (its logs, summary and report: the trial run
/// again, which must give the same outcome: robust.json says whether it did), and
/// DIR/report.html. Returns robust.json. Throws std::runtime_error naming a file that cannot be
/// written.
nlohmann::ordered_json WriteRobustFolder(const std::string& dir, const opt::JumpTask& task,
                                         const RobustResult& result, const RobustOptions& options);

}  // namespace caper::robust
