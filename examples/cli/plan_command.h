#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper plan TASK [--json] [--knot-scale S] [--limited-memory]`: solves the SRB contact-timing
/// optimization (§II-B) for a built-in task name or a YAML file and prints the optimal timings.
/// Exit codes: 0 solved, 1 the solver failed (its status is printed), 2 bad input (unknown task,
/// bad file).
void AddPlanCommand(CLI::App& app);

}  // namespace caper::cli
