#include "systems/planners/manual_timing_planner.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "optimization/srb_timing/solve_srb_timing.h"

namespace caper {

opt::JumpTask TaskWithFixedTimings(const opt::JumpTask& task,
                                   const std::vector<double>& durations) {
  if (durations.size() != task.phases.size()) {
    throw std::invalid_argument("TaskWithFixedTimings: task '" + task.name + "' has " +
                                std::to_string(task.phases.size()) + " phases, " +
                                std::to_string(durations.size()) + " durations given");
  }
  opt::JumpTask fixed = task;
  for (size_t i = 0; i < durations.size(); ++i) {
    if (!(durations[i] > 0.0)) {
      throw std::invalid_argument("TaskWithFixedTimings: duration of phase '" +
                                  task.phases[i].name + "' must be positive");
    }
    opt::ContactPhase& phase = fixed.phases[i];
    phase.min_duration = phase.max_duration = phase.initial_duration = durations[i];
  }
  const double total = std::accumulate(durations.begin(), durations.end(), 0.0);
  fixed.min_total_time = std::min(fixed.min_total_time, total);
  fixed.max_total_time = std::max(fixed.max_total_time, total);
  return fixed;
}

ManualTimingPlanner::ManualTimingPlanner(const opt::JumpTask& task, std::vector<double> durations,
                                         opt::SrbTimingOptions options)
    : durations_(std::move(durations)), options_(std::move(options)) {
  set_name("manual_timing_planner");
  DeclareAbstractParameter(TaskWithFixedTimings(task, durations_));
  DeclareAbstractOutputPort("srb_plan", opt::SrbPlan{}, &ManualTimingPlanner::CalcPlan,
                            {DependencyTicket::Parameters()});
}

void ManualTimingPlanner::CalcPlan(const Context& context, opt::SrbPlan* plan) const {
  const auto& task = context.as_leaf().get_abstract_parameter<opt::JumpTask>(0);
  *plan = opt::SolveSrbTiming(task, options_);
  if (!plan->ok()) {
    std::ostringstream timings;
    for (const double d : durations_) timings << " " << d;
    const opt::SrbSolveReport& r = plan->report;
    throw std::runtime_error("ManualTimingPlanner '" + get_name() + "': task '" + task.name +
                             "': the SRB problem at the timings" + timings.str() + " s failed: " +
                             r.backend_status + " (status " + opt::ToString(r.status) + ")");
  }
}

}  // namespace caper
