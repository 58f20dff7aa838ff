#pragma once

// Test support: a synthetic run directory in the format `caper run` writes (summary.json and the
// 1 kHz CSV logs): the A1 standing, crouching, hopping forward 0.2 m with a small pitch swing, and
// landing. Not a simulation: the numbers are smooth and plausible, which is all a report needs.

#include <string>

#include <nlohmann/json.hpp>

namespace caper::report::testing {

struct SyntheticRunOptions {
  double duration_s = 1.2;
  bool success = true;
  double peak_torque_nm = 25.0;  ///< set above 33.5 to exercise the violation highlight
  bool write_logs = true;   ///< false: no simulation logs (a run that failed before simulating)
  bool write_plan = false;  ///< joint_plan.csv at 10 ms knots
};

/// The summary.json of the synthetic run (written by WriteSyntheticRun).
nlohmann::json SyntheticSummary(const SyntheticRunOptions& options);

/// Writes the run into `dir` (created, emptied first).
void WriteSyntheticRun(const std::string& dir, const SyntheticRunOptions& options = {});

/// A fresh empty folder under the test temp dir, named after the current test.
std::string FreshTestDir(const std::string& suffix = "");

}  // namespace caper::report::testing
