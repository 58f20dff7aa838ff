#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper report DIR [--no-png] [--no-html] [--snapshots N] [--rate HZ] [--json]`: writes
/// DIR/report.html and DIR/plots/*.png for a run directory written by `caper run` or
/// `caper simulate` (see report/report.h). Prints the written paths and the run's verdict.
/// Exit codes: 0 written, 1 writing failed (e.g. gnuplot missing or failing), 2 bad input (no such
/// directory, missing or garbled summary.json, a CSV without a contract column: one line naming
/// the file and column).
void AddReportCommand(CLI::App& app);

}  // namespace caper::cli
