#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "optimization/srb_timing/srb_plan.h"

namespace caper::opt {

/// An SrbPlan as JSON: its timings, schedule, the resampled reference and the solve report (the
/// knot solution is not kept: the plan's consumers read the samples).
nlohmann::json SrbPlanToJson(const SrbPlan& plan);
/// Throws std::invalid_argument naming `source` and the key when a key is missing or
/// inconsistent.
SrbPlan SrbPlanFromJson(const nlohmann::json& j, const std::string& source);

void SaveSrbPlan(const SrbPlan& plan, const std::string& path);
SrbPlan LoadSrbPlan(const std::string& path);

}  // namespace caper::opt
