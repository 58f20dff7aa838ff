#pragma once

#include <vector>

#include "framework/core/leaf_system.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "optimization/srb_timing/srb_timing_options.h"

namespace caper {

/// `task` with every phase duration fixed: T_i,min = T_i,max = T_i,initial = durations[i], and the
/// total-time bounds (2g) widened to contain their sum. Throws std::invalid_argument if the sizes
/// differ or a duration is not positive.
opt::JumpTask TaskWithFixedTimings(const opt::JumpTask& task, const std::vector<double>& durations);

/// The hand-chosen contact timings of the paper's §IV-B (Figs. 4, 5): a stand-in for SrbPlanner
/// that emits the SRB plan at fixed durations T_i instead of optimal ones. It solves problem (2)
/// with each T_i bounded to its manual value (min = max; TaskWithFixedTimings), so the body
/// reference is still dynamically consistent and only the timing choice differs.
///
/// Ports: output `srb_plan` (abstract opt::SrbPlan; depends on the parameters only), as
/// SrbPlanner's.
/// Throws: std::runtime_error when the SRB problem at these timings fails (naming the block, the
/// task, the timings and the solver's status), std::invalid_argument as TaskWithFixedTimings.
class ManualTimingPlanner final : public LeafSystem {
 public:
  ManualTimingPlanner(const opt::JumpTask& task, std::vector<double> durations,
                      opt::SrbTimingOptions options = {});

  const std::vector<double>& durations() const { return durations_; }

 private:
  void CalcPlan(const Context& context, opt::SrbPlan* plan) const;
  std::vector<double> durations_;
  opt::SrbTimingOptions options_;
};

}  // namespace caper
