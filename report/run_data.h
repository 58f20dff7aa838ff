#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/csv_table.h"

namespace caper::report {

/// One run directory as written by `caper run` / `caper simulate`, read and checked:
/// summary.json (required) and the simulation logs state.csv, reference.csv, torque.csv,
/// contact_forces.csv, mode.csv, and the plan joint_plan.csv (each optional: a failed run may stop
/// before simulating, but a file that is there must have its columns).
struct RunData {
  std::string dir;
  nlohmann::json summary;  ///< summary.json as read
  std::string task;
  std::vector<std::string> feet;    ///< e.g. FR, FL, RR, RL
  std::vector<std::string> joints;  ///< e.g. FR_hip, FR_thigh, FR_calf, ...
  double torque_limit = 33.5;       ///< N·m
  double speed_limit = 21.0;        ///< rad/s
  std::optional<CsvTable> state, reference, torque, contact_forces, mode;
  /// The full-body plan at its knots (optional): replayed and plotted when there is no state.csv.
  std::optional<CsvTable> joint_plan;

  /// The motion to replay: state.csv, else joint_plan.csv, else null.
  const CsvTable* Motion() const;
  /// True when Motion() is the plan (the run has no simulation log).
  bool MotionIsPlan() const { return !state && joint_plan; }

  /// The path of `name` inside dir.
  std::string PathOf(const std::string& name) const;
};

/// Reads and checks run directory `dir`. feet, joints and limits default to the A1's when
/// summary.json has none.
/// Throws ReportInputError (one line naming the file, and the key or column) if dir is not a
/// directory, summary.json is missing, not JSON or not an object, has no "task" string, or has
/// "feet", "joints" or "limits" of the wrong type; if a CSV that is present cannot be read or lacks
/// a column of the contract (listed in the README's "Report" section).
RunData LoadRun(const std::string& dir);

/// The columns each log must have, for the given foot and joint names.
std::vector<std::string> JointPlanColumns(const std::vector<std::string>& joints);
std::vector<std::string> StateColumns(const std::vector<std::string>& joints);
std::vector<std::string> ReferenceColumns(const std::vector<std::string>& joints);
std::vector<std::string> ContactForceColumns(const std::vector<std::string>& feet);
std::vector<std::string> ModeColumns(const std::vector<std::string>& feet);

}  // namespace caper::report
