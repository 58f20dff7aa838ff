#pragma once

#include <string>
#include <vector>

#include "report/plot_set.h"
#include "report/run_data.h"

namespace caper::report {

/// The one-glance judgement at the top of a report.
struct RunVerdict {
  std::string level;     ///< "ok", "warn" (a limit exceeded, odd data) or "failed"
  std::string headline;  ///< one line, e.g. "Jump succeeded: landed 0.021 m from the target"
  std::vector<std::string> problems;  ///< why it failed: a stage missing, not ok, or unsuccessful
  std::vector<std::string> warnings;  ///< limits exceeded (planned or measured), missing logs
};

/// Failed when summary.json lacks srb, full_body or simulation, when a stage's status is not "ok",
/// or when simulation.success is not true (its failure reason is quoted). Warnings: a planned or
/// measured torque or joint speed above its limit, a body contact, a missing log.
RunVerdict JudgeRun(const RunData& run, const RunPeaks& peaks);

}  // namespace caper::report
