#pragma once

// The report of one run directory: report.html (a self-contained page with a three.js replay and
// uPlot plots) and plots/*.png (gnuplot), from summary.json and the simulation logs. The run
// directory's contract is in the README's "Report" section.

#include <string>
#include <vector>

#include "report/run_verdict.h"

namespace caper::report {

struct ReportOptions {
  bool html = true;             ///< write DIR/report.html
  bool png = true;              ///< write DIR/plots/*.png (needs gnuplot)
  double replay_rate_hz = 100;  ///< frames of the replay and of the snapshot strip
  int snapshots = 8;            ///< instants in plots/snapshots.png
  std::string urdf;             ///< robot model; empty: the A1 (data/robots/a1/a1.urdf)
  std::string gnuplot = "gnuplot";
};

struct ReportResult {
  std::string html_path;               ///< empty if not written
  std::vector<std::string> png_paths;  ///< written PNGs
  RunVerdict verdict;
};

/// Reads run directory `run_dir` and writes its report into it.
/// Throws ReportInputError for bad input (see LoadRun: a missing directory or summary.json,
/// garbled JSON, a CSV without a contract column) and std::runtime_error if a file cannot be
/// written or gnuplot fails. A gnuplot failure still leaves report.html (without the snapshot strip
/// it would embed): the error is thrown after the page is written.
ReportResult WriteReport(const std::string& run_dir, const ReportOptions& options = {});

}  // namespace caper::report
