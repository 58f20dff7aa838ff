#include "report/run_verdict.h"

#include "framework/math/format_fixed.h"

namespace caper::report {
namespace {

using math::FormatFixed;

const nlohmann::json* Section(const RunData& run, const char* key) {
  const auto it = run.summary.find(key);
  return it != run.summary.end() && it->is_object() ? &*it : nullptr;
}

std::string Text(const nlohmann::json& section, const char* key) {
  const auto it = section.find(key);
  if (it == section.end()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

void CheckStage(const RunData& run, const char* key, const std::string& name, RunVerdict& verdict) {
  const nlohmann::json* section = Section(run, key);
  if (!section) {
    verdict.problems.push_back(name + ": did not run (no '" + key + "' in summary.json)");
    return;
  }
  const std::string status = Text(*section, "status");
  if (status != "ok") {
    verdict.problems.push_back(name + " failed: " + (status.empty() ? "no status" : status));
  }
}

void CheckLimit(const nlohmann::json* section, const char* key, double limit,
                const std::string& what, const std::string& unit, RunVerdict& verdict) {
  if (!section) return;
  const auto it = section->find(key);
  if (it == section->end() || !it->is_number()) return;
  const double value = it->get<double>();
  if (value > limit) {
    verdict.warnings.push_back(what + " " + FormatFixed(value, 2) + " " + unit +
                               " exceeds the limit " + FormatFixed(limit, 2) + " " + unit);
  }
}

}  // namespace

RunVerdict JudgeRun(const RunData& run, const RunPeaks& peaks) {
  RunVerdict verdict;
  CheckStage(run, "srb", "SRB contact-timing optimization", verdict);
  CheckStage(run, "full_body", "Full-body trajectory optimization", verdict);
  const nlohmann::json* simulation = Section(run, "simulation");
  if (!simulation) {
    verdict.problems.push_back(
        "Closed-loop simulation: did not run (no 'simulation' in "
        "summary.json)");
  } else {
    const auto success = simulation->find("success");
    const bool ok = success != simulation->end() && success->is_boolean() && success->get<bool>();
    if (!ok) {
      const std::string failure = Text(*simulation, "failure");
      verdict.problems.push_back("Simulation failed: " +
                                 (failure.empty() ? std::string("no reason given") : failure));
    }
    const auto contact = simulation->find("body_contact");
    if (contact != simulation->end() && contact->is_boolean() && contact->get<bool>()) {
      verdict.warnings.push_back("The trunk or a knee touched the terrain (body_contact)");
    }
    if (!run.state) {
      verdict.warnings.push_back(run.joint_plan ? "No state.csv: the replay shows the plan"
                                                : "No state.csv: nothing to replay");
    }
  }
  CheckLimit(Section(run, "full_body"), "max_torque_nm", run.torque_limit, "Planned peak torque",
             "N·m", verdict);
  CheckLimit(Section(run, "full_body"), "max_joint_speed_rad_s", run.speed_limit,
             "Planned peak joint speed", "rad/s", verdict);
  if (peaks.has_torque && peaks.torque > run.torque_limit + 1e-9) {
    verdict.warnings.push_back("Applied torque " + FormatFixed(peaks.torque, 2) + " N·m (" +
                               peaks.torque_joint + ", t = " + FormatFixed(peaks.torque_time, 3) +
                               " s) exceeds the limit " + FormatFixed(run.torque_limit, 2) +
                               " N·m");
  }
  if (peaks.has_speed && peaks.speed > run.speed_limit + 1e-9) {
    verdict.warnings.push_back("Joint speed " + FormatFixed(peaks.speed, 2) + " rad/s (" +
                               peaks.speed_joint + ", t = " + FormatFixed(peaks.speed_time, 3) +
                               " s) exceeds the limit " + FormatFixed(run.speed_limit, 2) +
                               " rad/s");
  }
  if (!verdict.problems.empty()) {
    verdict.level = "failed";
    verdict.headline = "Run FAILED: " + verdict.problems.front();
  } else {
    verdict.level = verdict.warnings.empty() ? "ok" : "warn";
    std::string landed;
    if (simulation && simulation->contains("final_position_error_m") &&
        (*simulation)["final_position_error_m"].is_number()) {
      landed = ": landed " + FormatFixed((*simulation)["final_position_error_m"].get<double>(), 3) +
               " m from the target";
    }
    verdict.headline = "Jump succeeded" + landed;
    if (!verdict.warnings.empty()) verdict.headline += " (with warnings)";
  }
  return verdict;
}

}  // namespace caper::report
