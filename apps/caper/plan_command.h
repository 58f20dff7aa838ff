#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper plan TASK [--json] [--knot-scale S] [--limited-memory]`: solves the SRB contact-timing
/// optimization (§II-B) for a built-in task name or a YAML file and prints the optimal timings.
/// Exit codes: 0 solved, 1 the solver failed (its status is printed), 2 bad input (unknown task,
/// bad file; one line on stderr naming it). `--json` prints {task, status ("ok" or the failure),
/// backend_status, success, timings_s, total_time_s, solve_time_s, iterations, max_so3_error,
/// max_constraint_violation}.
void AddPlanCommand(CLI::App& app);

}  // namespace caper::cli
