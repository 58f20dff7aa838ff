#include "apps/robust/robust_run.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "apps/run_folder/run_folder_plan_cache.h"
#include "framework/common/atomic_file.h"
#include "framework/common/interruption.h"
#include "models/a1/a1_model.h"
#include "optimization/plan_io/json_io.h"
#include "report/report.h"
#include "report/robust_page.h"
#include "systems/pipeline/jump_outcome_json.h"

namespace caper::robust {
namespace fs = std::filesystem;
namespace {

int UsableCores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

// The per-trial options: the run's, with the trials' planners answering from `cache`, logging
// only when the trial's logs are kept.
JumpSimulationOptions TrialOptions(const RobustOptions& options, std::shared_ptr<PlanCache> cache,
                                   bool log) {
  JumpSimulationOptions simulation = cli::RunSimulationOptions(options.run);
  simulation.pipeline.plan_cache = std::move(cache);
  simulation.log = log;
  return simulation;
}

TrialDraw Draw(const RobustOptions& options, const JumpSimulationOptions& simulation, int i) {
  const multibody::Model& model =
      simulation.pipeline.model ? *simulation.pipeline.model : a1::A1Model();
  return DrawTrial(options.ranges, options.seed, i, static_cast<int>(model.nv) - 6,
                   simulation.pipeline.plant.contact.friction_coefficient, model.TotalMass(),
                   simulation.pipeline.joint_pd_period);
}

}  // namespace

Spread SpreadOf(std::vector<double> values) {
  Spread s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double q) {
    const double position = q * static_cast<double>(values.size() - 1);
    const std::size_t below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] +
           (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  s.median = quantile(0.5);
  s.p90 = quantile(0.9);
  s.max = values.back();
  return s;
}

std::pair<double, double> WilsonInterval(int successes, int trials) {
  if (trials <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;  // the 97.5 % normal quantile
  const double n = trials, p = successes / n, z2 = z * z;
  const double center = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

RobustResult RunRobust(const opt::JumpTask& task, const RobustOptions& options) {
  if (options.trials < 1) throw std::invalid_argument("caper robust: --trials must be >= 1");
  RobustResult result;
  result.task = task.name;
  // Plan once, into the run folder's plan cache (a second run with the same task reuses it), or
  // take the plans given.
  cli::MakeRunDirectory(options.run.out_dir);
  result.plans = options.given_plans ? *options.given_plans
                                     : cli::RunJump(task, options.run, /*simulate=*/false).plans;
  if (!result.plans.ok()) return result;
  const opt::SrbPlan* srb = options.given_plans ? &result.plans.srb : nullptr;
  const opt::JointPlan* joint = options.given_plans ? &result.plans.joint_plan : nullptr;

  // Every trial's planners answer from memory, filled from the folder by the first lookup.
  const auto cache = std::make_shared<MemoryPlanCache>(
      std::make_shared<cli::RunFolderPlanCache>(options.run.out_dir, true));
  const JumpSimulationOptions simulation = TrialOptions(options, cache, /*log=*/false);
  const double landing_after = LandingWorldTime(result.plans.srb);
  result.trials.resize(options.trials);
  result.jobs = std::clamp(options.jobs > 0 ? options.jobs : UsableCores(), 1, options.trials);
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < options.trials && !StopRequested(); i = next++) {
      TrialResult& trial = result.trials[i];
      trial.draw = Draw(options, simulation, i);
      try {
        trial.outcome =
            RunTrial(task, simulation, options.ranges, trial.draw, landing_after, srb, joint)
                .outcome;
      } catch (const std::exception& e) {
        trial.error = e.what();
        trial.outcome.failure = std::string("error: ") + e.what();
        trial.outcome.failure_reason = "error";
      }
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (int t = 1; t < result.jobs; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Trials cut short are not outcomes: no rate is computed from them, nothing is written.
  if (StopRequested()) {
    throw std::runtime_error("interrupted during the trials; no results written");
  }

  std::vector<double> errors, tilts;
  double worst_error = -1.0;
  bool worst_failed = false;
  for (int i = 0; i < options.trials; ++i) {
    const JumpOutcome& o = result.trials[i].outcome;
    if (o.success) {
      ++result.successes;
    } else {
      ++result.failures[o.failure_reason];
    }
    errors.push_back(o.final_position_error_m);
    tilts.push_back(o.max_tilt_after_landing_deg);
    // The worst: failed before succeeded, then the furthest from its target.
    const bool failed = !o.success;
    if (result.worst < 0 || (failed && !worst_failed) ||
        (failed == worst_failed && o.final_position_error_m > worst_error)) {
      result.worst = i;
      worst_error = o.final_position_error_m;
      worst_failed = failed;
    }
  }
  result.final_position_error_m = SpreadOf(errors);
  result.max_tilt_after_landing_deg = SpreadOf(tilts);
  return result;
}

nlohmann::ordered_json RobustJson(const RobustResult& r, const RobustOptions& options) {
  const auto spread = [](const Spread& s) {
    return nlohmann::ordered_json{{"median", s.median}, {"p90", s.p90}, {"max", s.max}};
  };
  nlohmann::ordered_json j;
  j["task"] = r.task;
  j["trials"] = static_cast<int>(r.trials.size());
  j["seed"] = options.seed;
  j["successes"] = r.successes;
  j["success_rate"] = r.trials.empty() ? 0.0 : r.successes / static_cast<double>(r.trials.size());
  const auto [lo, hi] = WilsonInterval(r.successes, static_cast<int>(r.trials.size()));
  j["success_rate_ci95"] = {lo, hi};
  j["failures"] = nlohmann::ordered_json::object();
  for (const auto& [reason, count] : r.failures) j["failures"][reason] = count;
  j["final_position_error_m"] = spread(r.final_position_error_m);
  j["max_tilt_after_landing_deg"] = spread(r.max_tilt_after_landing_deg);
  j["worst_trial"] = r.worst;
  j["perturbations"] = PerturbationsToJson(options.ranges);
  j["success_criteria"] = {{"max_tilt_deg", options.run.simulation.max_tilt_deg},
                           {"max_position_error_m", options.run.simulation.max_position_error_m},
                           {"max_yaw_error_deg", options.run.simulation.max_yaw_error_deg},
                           {"settle_time_s", options.run.simulation.settle_time}};
  const JumpPipelineOptions& pipeline = options.run.simulation.pipeline;
  j["controllers"] = {
      {"predict_landing_posture", pipeline.predict_landing_posture},
      {"landing_friction_coefficient", pipeline.landing.friction_coefficient},
      {"landing_kp_position", {pipeline.landing.kp_position.x(), pipeline.landing.kp_position.z()}},
      {"landing_kd_position",
       {pipeline.landing.kd_position.x(), pipeline.landing.kd_position.z()}}};
  return j;
}

nlohmann::ordered_json WriteRobustFolder(const std::string& dir, const opt::JumpTask& task,
                                         const RobustResult& r, const RobustOptions& options) {
  const fs::path d(dir);
  nlohmann::ordered_json json = RobustJson(r, options);

  // trials.csv: the outcome, then every drawn value.
  const int num_joints =
      r.trials.empty() ? 0 : static_cast<int>(r.trials.front().draw.torque_scale.size());
  std::string csv =
      "trial,success,failure_reason,final_position_error_m,final_yaw_error_deg,final_tilt_deg,"
      "max_tilt_after_landing_deg,touchdown_time_s,body_contact";
  for (const std::string& c : TrialDrawColumns(num_joints)) csv += "," + c;
  csv += "\n";
  char number[40];
  for (const TrialResult& t : r.trials) {
    const JumpOutcome& o = t.outcome;
    csv += std::to_string(t.draw.index) + "," + (o.success ? "1" : "0") + "," + o.failure_reason;
    for (const double x : {o.final_position_error_m, o.final_yaw_error_deg, o.final_tilt_deg,
                           o.max_tilt_after_landing_deg, o.touchdown_time_s}) {
      std::snprintf(number, sizeof(number), ",%.9g", x);
      csv += number;
    }
    csv += o.body_contact ? ",1" : ",0";
    for (const double x : TrialDrawValues(t.draw)) {
      std::snprintf(number, sizeof(number), ",%.9g", x);
      csv += number;
    }
    csv += "\n";
  }
  WriteFileAtomically((d / "trials.csv").string(), csv);

  // The worst trial again, with its logs, as a run folder the report can draw: the same world
  // must give the same landing (a trial depends on its seed alone).
  std::string worst_link;
  if (r.worst >= 0) {
    const TrialResult& worst = r.trials[r.worst];
    const fs::path worst_dir = d / "worst";
    cli::MakeRunDirectory(worst_dir.string());
    const auto cache = std::make_shared<MemoryPlanCache>(
        std::make_shared<cli::RunFolderPlanCache>(options.run.out_dir, true));
    const JumpSimulationResult again =
        RunTrial(task, TrialOptions(options, cache, /*log=*/true), options.ranges, worst.draw,
                 LandingWorldTime(r.plans.srb), options.given_plans ? &r.plans.srb : nullptr,
                 options.given_plans ? &r.plans.joint_plan : nullptr);
    json["worst_trial_reproduced"] =
        again.outcome.success == worst.outcome.success &&
        again.outcome.final_position_error_m == worst.outcome.final_position_error_m;
    cli::WriteSimulationLogs(worst_dir.string(), r.plans.srb, again);
    nlohmann::ordered_json simulation = JumpOutcomeToJson(again.outcome);
    const std::vector<std::string> columns = TrialDrawColumns(num_joints);
    const std::vector<double> values = TrialDrawValues(worst.draw);
    nlohmann::ordered_json drawn;
    for (std::size_t c = 0; c < columns.size(); ++c) drawn[columns[c]] = values[c];
    simulation["trial"] = {{"index", worst.draw.index}, {"drawn", drawn}};
    cli::WriteSummary(worst_dir.string(), task, r.plans, simulation);
    try {
      report::ReportOptions report_options;
      report_options.png = false;  // the page is what the study links to
      report::WriteReport(worst_dir.string(), report_options);
      worst_link = "worst/report.html";
    } catch (const std::exception& e) {
      std::fprintf(stderr, "caper robust: the worst trial's report was not written: %s\n",
                   e.what());
    }
  }
  opt::WriteJsonFile(json, (d / "robust.json").string());

  report::RobustPage page;
  page.task = r.task;
  page.trials = static_cast<int>(r.trials.size());
  page.successes = r.successes;
  std::tie(page.ci_low, page.ci_high) = WilsonInterval(r.successes, page.trials);
  page.failures.assign(r.failures.begin(), r.failures.end());
  page.columns = TrialDrawColumns(num_joints);
  for (const TrialResult& t : r.trials) {
    page.values.push_back(TrialDrawValues(t.draw));
    page.success.push_back(t.outcome.success);
    page.position_error.push_back(t.outcome.final_position_error_m);
    page.failure.push_back(t.outcome.failure_reason);
  }
  page.max_position_error = options.run.simulation.max_position_error_m;
  page.worst_trial = r.worst;
  page.worst_report = worst_link;
  report::WriteRobustPage((d / "report.html").string(), page);
  return json;
}

}  // namespace caper::robust
