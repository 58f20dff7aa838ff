#pragma once

#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "optimization/srb_timing/srb_timing_options.h"

namespace caper::opt {

/// Solves problem (2) for `task` (see SrbTranscription for the transcription) with Ipopt (or
/// options.backend) and returns the plan: optimal T_i, the knot solution and its resampling. The
/// plan always carries the solve report; when the solve failed or the SO(3) check did not pass,
/// report.success is false (plan.ok()) and the reference is the last iterate, for diagnosis only.
/// Throws std::invalid_argument on an inconsistent task or options (see SrbTranscription).
SrbPlan SolveSrbTiming(const JumpTask& task, const SrbTimingOptions& options = {});

}  // namespace caper::opt
