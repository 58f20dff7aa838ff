#pragma once

// The page of a robustness study (`caper robust`): DIR/report.html, one self-contained file
// (inline SVG, no script): the success rate with its interval, the failures by reason, a
// histogram of the landing error, the landing error against every perturbation drawn (which
// perturbations the failures come from), and the worst trial's replay (its own run folder's
// report, framed).

#include <string>
#include <utility>
#include <vector>

namespace caper::report {

struct RobustPage {
  std::string task;
  int trials = 0;
  int successes = 0;
  double ci_low = 0.0, ci_high = 1.0;                 ///< Wilson 95 % interval of the success rate
  std::vector<std::pair<std::string, int>> failures;  ///< reason, count
  std::vector<std::string> columns;                   ///< the drawn values' names
  std::vector<std::vector<double>> values;            ///< per trial, one per column
  std::vector<bool> success;                          ///< per trial
  std::vector<double> position_error;                 ///< per trial (m)
  std::vector<std::string> failure;                   ///< per trial, the reason ("" on success)
  double max_position_error = 0.1;                    ///< the success bar (m)
  int worst_trial = -1;
  std::string worst_report;  ///< relative link, "" if none
};

/// Writes the page to `path` (atomically). Throws std::invalid_argument if the per-trial vectors
/// do not all have `trials` entries (or a row of values is not one per column), and
/// std::runtime_error naming the path if it cannot be written.
void WriteRobustPage(const std::string& path, const RobustPage& page);

}  // namespace caper::report
