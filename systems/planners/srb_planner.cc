#include "systems/planners/srb_planner.h"

#include <stdexcept>

#include "optimization/srb_timing/solve_srb_timing.h"
#include "systems/planners/plan_key.h"

namespace caper {

SrbPlanner::SrbPlanner(const opt::JumpTask& task, opt::SrbTimingOptions options,
                       std::shared_ptr<PlanCache> cache)
    : options_(std::move(options)), cache_(std::move(cache)) {
  set_name("srb_planner");
  DeclareAbstractParameter(task);
  DeclareAbstractOutputPort("srb_plan", opt::SrbPlan{}, &SrbPlanner::CalcPlan,
                            {DependencyTicket::Parameters()});
}

const opt::JumpTask& SrbPlanner::GetTask(const Context& context) const {
  ValidateContext(context);
  return context.as_leaf().get_abstract_parameter<opt::JumpTask>(0);
}

void SrbPlanner::SetTask(Context* context, const opt::JumpTask& task) const {
  ValidateContext(*context);
  context->as_leaf().get_mutable_abstract_parameter<opt::JumpTask>(0) = task;
}

void SrbPlanner::CalcPlan(const Context& context, opt::SrbPlan* plan) const {
  const opt::JumpTask& task = GetTask(context);
  const std::string key = cache_ ? SrbPlanKey(task, options_) : std::string();
  if (cache_) {
    if (std::optional<opt::SrbPlan> cached = cache_->FindSrbPlan(key)) {
      *plan = std::move(*cached);
      plan->report.from_cache = true;
      return;
    }
  }
  *plan = opt::SolveSrbTiming(task, options_);
  if (cache_) cache_->StoreSrbPlan(key, *plan);
  if (!plan->ok()) {
    const opt::SrbSolveReport& r = plan->report;
    throw std::runtime_error("SrbPlanner '" + get_name() + "': task '" + task.name +
                             "': the SRB timing optimization failed: " + r.backend_status +
                             " (status " + opt::ToString(r.status) + ", " +
                             std::to_string(r.iterations) + " iterations, SO(3) check " +
                             (r.so3_ok ? "passed" : "failed") + ")");
  }
}

}  // namespace caper
