#pragma once

// The keys under which the planner blocks cache their plans (plan_cache.h). A key is a hash of
// a text naming everything the plan depends on: the plan format, the code's version and source
// revision (framework/common/version.h), the task (every key, jump_task_writer.h), every
// option that changes the result, the robot model's numbers and, for the joint plan, the SRB
// plan's content. Options that change only how a solve runs (print level, callbacks, threads,
// the wall-time limit, BLAS threads, heap retention) are left out: the plan is the same.
// A new option that changes the result must be added to the fingerprint in plan_key.cc.

#include <string>

#include "models/multibody/model.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "optimization/srb_timing/srb_timing_options.h"
#include "systems/planners/full_body_planner.h"

namespace caper {

/// Bump when a plan file's content or meaning changes in a way the source revision does not
/// show (it always changes with the code, so this matters only for builds without git).
inline constexpr const char* kPlanFormat = "caper-plans-2";

/// The key of the SRB plan SrbPlanner makes for `task` with `options` (the task without its
/// full-body settings, which the SRB problem does not read).
std::string SrbPlanKey(const opt::JumpTask& task, const opt::SrbTimingOptions& options);

/// The key of the joint plan FullBodyPlanner makes on `model` for `task` from `srb_plan`.
std::string JointPlanKey(const multibody::Model& model, const opt::JumpTask& task,
                         const opt::SrbPlan& srb_plan, const FullBodyPlannerOptions& options);

/// The texts those keys hash (for tests and for a reader wondering why a plan was not reused).
std::string SrbPlanKeyText(const opt::JumpTask& task, const opt::SrbTimingOptions& options);
std::string JointPlanKeyText(const multibody::Model& model, const opt::JumpTask& task,
                             const opt::SrbPlan& srb_plan, const FullBodyPlannerOptions& options);

}  // namespace caper
