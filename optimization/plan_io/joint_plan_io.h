#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "optimization/full_body/joint_plan.h"

namespace caper::opt {

/// A JointPlan as JSON: {"task", "dt", "feet", "posing_time", "q", "v", "joint_torques",
/// "foot_positions", "foot_velocities", "contact_forces"} with matrices as arrays of knots.
nlohmann::json JointPlanToJson(const JointPlan& plan);
/// Throws std::invalid_argument naming `source` and the key when a key is missing, has the wrong
/// type, or the matrices do not have one column per knot with consistent sizes.
JointPlan JointPlanFromJson(const nlohmann::json& j, const std::string& source);

/// Writes / reads a plan file. Throw std::runtime_error naming the file if it cannot be written or
/// read or is not JSON, and what JointPlanFromJson throws.
void SaveJointPlan(const JointPlan& plan, const std::string& path);
JointPlan LoadJointPlan(const std::string& path);

}  // namespace caper::opt
