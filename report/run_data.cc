#include "report/run_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "report/report_input_error.h"

namespace caper::report {
namespace fs = std::filesystem;

std::vector<std::string> StateColumns(const std::vector<std::string>& joints) {
  std::vector<std::string> names{"time", "x", "y", "z", "qx", "qy", "qz", "qw"};
  names.insert(names.end(), joints.begin(), joints.end());
  for (const char* v : {"vx", "vy", "vz", "wx", "wy", "wz"}) names.push_back(v);
  for (const std::string& j : joints) names.push_back(j + "_v");
  return names;
}

std::vector<std::string> ReferenceColumns(const std::vector<std::string>& joints) {
  std::vector<std::string> names{"time"};
  for (const char* suffix : {"_q_des", "_v_des", "_tau_des"}) {
    for (const std::string& j : joints) names.push_back(j + suffix);
  }
  for (const char* c :
       {"com_x_ref", "com_y_ref", "com_z_ref", "qx_ref", "qy_ref", "qz_ref", "qw_ref"}) {
    names.push_back(c);
  }
  return names;
}

std::vector<std::string> ContactForceColumns(const std::vector<std::string>& feet) {
  std::vector<std::string> names{"time"};
  for (const std::string& f : feet) {
    for (const char* axis : {"_fx", "_fy", "_fz"}) names.push_back(f + axis);
  }
  return names;
}

std::vector<std::string> ModeColumns(const std::vector<std::string>& feet) {
  std::vector<std::string> names{"time", "mode"};
  names.insert(names.end(), feet.begin(), feet.end());
  return names;
}

std::vector<std::string> JointPlanColumns(const std::vector<std::string>& joints) {
  std::vector<std::string> names{"time", "x", "y", "z", "qx", "qy", "qz", "qw"};
  names.insert(names.end(), joints.begin(), joints.end());
  for (const std::string& j : joints) names.push_back(j + "_tau");
  return names;
}

const CsvTable* RunData::Motion() const {
  if (state) return &*state;
  return joint_plan ? &*joint_plan : nullptr;
}

std::string RunData::PathOf(const std::string& name) const {
  return (fs::path(dir) / name).string();
}

namespace {

std::string FormatNumber(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::vector<std::string> StringList(const nlohmann::json& summary, const char* key,
                                    const std::string& path, std::vector<std::string> fallback) {
  if (!summary.contains(key)) return fallback;
  const nlohmann::json& value = summary.at(key);
  std::vector<std::string> out;
  if (value.is_array()) {
    for (const auto& item : value) {
      if (!item.is_string()) break;
      out.push_back(item.get<std::string>());
    }
  }
  if (!value.is_array() || out.size() != value.size() || out.empty()) {
    throw ReportInputError(path + ": '" + key + "' is not a non-empty list of names");
  }
  return out;
}

double Limit(const nlohmann::json& limits, const char* key, const std::string& path,
             double fallback) {
  if (!limits.contains(key)) return fallback;
  if (!limits.at(key).is_number() || limits.at(key).get<double>() <= 0) {
    throw ReportInputError(path + ": 'limits." + key + "' is not a positive number");
  }
  return limits.at(key).get<double>();
}

// A log that is there must hold a motion to draw: rows, finite numbers, time increasing.
std::optional<CsvTable> ReadLog(const RunData& run, const std::string& name,
                                const std::vector<std::string>& columns) {
  const std::string path = run.PathOf(name);
  if (!fs::exists(path)) return std::nullopt;
  CsvTable table = CsvTable::Read(path);
  table.Require(columns);
  if (table.rows() == 0) throw ReportInputError(path + ": no rows (only a header)");
  // Line numbers count the header as line 1.
  for (const std::string& column : table.header()) {
    const std::vector<double>& values = table.Column(column);
    for (int r = 0; r < table.rows(); ++r) {
      if (!std::isfinite(values[r])) {
        throw ReportInputError(path + ":" + std::to_string(r + 2) + ": column '" + column +
                               "': " + FormatNumber(values[r]) + " is not a finite number");
      }
    }
  }
  const std::vector<double>& time = table.Column("time");
  for (int r = 1; r < table.rows(); ++r) {
    if (!(time[r] > time[r - 1])) {
      throw ReportInputError(path + ":" + std::to_string(r + 2) +
                             ": column 'time': " + FormatNumber(time[r]) + " after " +
                             FormatNumber(time[r - 1]) + " (time must increase)");
    }
  }
  return table;
}

// A summary with a "simulation" says the closed loop ran: its logs must all be there, and
// state.csv must reach the simulated time (1 kHz rows, so within a few ms of it).
void CheckLogsOfTheSimulation(const RunData& run, const std::string& summary_path) {
  if (!run.summary.contains("simulation")) return;
  const std::pair<const char*, const std::optional<CsvTable>*> logs[] = {
      {"state.csv", &run.state},
      {"reference.csv", &run.reference},
      {"torque.csv", &run.torque},
      {"contact_forces.csv", &run.contact_forces},
      {"mode.csv", &run.mode}};
  for (const auto& [name, log] : logs) {
    if (!*log) {
      throw ReportInputError(run.PathOf(name) + ": missing, but " + summary_path +
                             " has a simulation");
    }
  }
  const nlohmann::json& simulation = run.summary["simulation"];
  if (simulation.is_object() && simulation.contains("simulated_time_s") &&
      simulation["simulated_time_s"].is_number()) {
    const double simulated = simulation["simulated_time_s"].get<double>();
    const double last = run.state->Column("time").back();
    if (last < simulated - 0.005) {
      throw ReportInputError(run.PathOf("state.csv") + ": ends at t = " + FormatNumber(last) +
                             " s, before the simulated " + FormatNumber(simulated) + " s of " +
                             summary_path + " (truncated?)");
    }
  }
}

}  // namespace

RunData LoadRun(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ReportInputError(dir + ": not a run directory");
  RunData run;
  run.dir = dir;
  const std::string summary_path = run.PathOf("summary.json");
  std::ifstream in(summary_path);
  if (!in) throw ReportInputError(summary_path + ": missing (not a run directory?)");
  try {
    run.summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    throw ReportInputError(summary_path + ": not valid JSON: " + what);
  }
  if (!run.summary.is_object()) throw ReportInputError(summary_path + ": not a JSON object");
  if (!run.summary.contains("task") || !run.summary["task"].is_string()) {
    throw ReportInputError(summary_path + ": no 'task' name");
  }
  run.task = run.summary["task"].get<std::string>();
  run.feet = StringList(run.summary, "feet", summary_path, {"FR", "FL", "RR", "RL"});
  std::vector<std::string> a1_joints;
  for (const std::string& leg : run.feet) {
    for (const char* joint : {"_hip", "_thigh", "_calf"}) a1_joints.push_back(leg + joint);
  }
  run.joints = StringList(run.summary, "joints", summary_path, a1_joints);
  if (run.summary.contains("limits")) {
    const nlohmann::json& limits = run.summary["limits"];
    if (!limits.is_object()) throw ReportInputError(summary_path + ": 'limits' is not an object");
    run.torque_limit = Limit(limits, "torque_nm", summary_path, run.torque_limit);
    run.speed_limit = Limit(limits, "joint_speed_rad_s", summary_path, run.speed_limit);
  }
  run.state = ReadLog(run, "state.csv", StateColumns(run.joints));
  run.reference = ReadLog(run, "reference.csv", ReferenceColumns(run.joints));
  std::vector<std::string> torque_columns{"time"};
  torque_columns.insert(torque_columns.end(), run.joints.begin(), run.joints.end());
  run.torque = ReadLog(run, "torque.csv", torque_columns);
  run.contact_forces = ReadLog(run, "contact_forces.csv", ContactForceColumns(run.feet));
  run.mode = ReadLog(run, "mode.csv", ModeColumns(run.feet));
  run.joint_plan = ReadLog(run, "joint_plan.csv", JointPlanColumns(run.joints));
  CheckLogsOfTheSimulation(run, summary_path);
  return run;
}

}  // namespace caper::report
