#pragma once

#include <memory>

#include "framework/core/leaf_system.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "optimization/srb_timing/srb_timing_options.h"
#include "systems/planners/plan_cache.h"

namespace caper {

/// The first block of Fig. 2: solves the SRB contact-timing optimization (§II-B, problem (2)) for
/// its task and offers the optimal timings and the 100 Hz body reference. The task is an abstract
/// parameter, so the plan is computed once per context when first asked for and cached until the
/// task changes. With a PlanCache the block asks it first, under SrbPlanKey (plan_key.h), and
/// stores what it solved, failed or not; a plan from the cache has report.from_cache set.
/// Progress: the options' solver.iteration_callback is called at every iteration.
///
/// Ports: output `srb_plan` (abstract opt::SrbPlan; depends on the parameters only).
/// Throws: std::runtime_error when the optimization fails, naming the block, the task and the
/// solver's status (a failed plan is never passed on); std::invalid_argument for an inconsistent
/// task.
class SrbPlanner final : public LeafSystem {
 public:
  explicit SrbPlanner(const opt::JumpTask& task, opt::SrbTimingOptions options = {},
                      std::shared_ptr<PlanCache> cache = nullptr);

  const opt::JumpTask& GetTask(const Context& context) const;
  /// Replaces the task in `context` (invalidating the cached plan).
  void SetTask(Context* context, const opt::JumpTask& task) const;

 private:
  void CalcPlan(const Context& context, opt::SrbPlan* plan) const;
  opt::SrbTimingOptions options_;
  std::shared_ptr<PlanCache> cache_;
};

}  // namespace caper
