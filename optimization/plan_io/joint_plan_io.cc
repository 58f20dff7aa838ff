#include "optimization/plan_io/joint_plan_io.h"

#include <stdexcept>
#include <vector>

#include "optimization/plan_io/json_io.h"

namespace caper::opt {

nlohmann::json JointPlanToJson(const JointPlan& plan) {
  return {{"task", plan.task},
          {"dt", plan.dt},
          {"feet", plan.feet},
          {"posing_time", plan.posing_time},
          {"q", MatrixToJson(plan.q)},
          {"v", MatrixToJson(plan.v)},
          {"joint_torques", MatrixToJson(plan.joint_torques)},
          {"foot_positions", MatrixToJson(plan.foot_positions)},
          {"foot_velocities", MatrixToJson(plan.foot_velocities)},
          {"contact_forces", MatrixToJson(plan.contact_forces)}};
}

JointPlan JointPlanFromJson(const nlohmann::json& j, const std::string& source) {
  JointPlan plan;
  plan.task = JsonGet<std::string>(j, "task", source);
  plan.dt = JsonGet<double>(j, "dt", source);
  plan.feet = JsonGet<std::vector<std::string>>(j, "feet", source);
  plan.posing_time = JsonGet<double>(j, "posing_time", source);
  const auto matrix = [&](const char* key, int rows) {
    if (!j.contains(key)) throw std::invalid_argument(source + ": key '" + key + "' is missing");
    return MatrixFromJson(j[key], source + ": key '" + key + "'", rows);
  };
  plan.q = matrix("q", -1);
  plan.v = matrix("v", -1);
  plan.joint_torques = matrix("joint_torques", -1);
  const int feet3 = 3 * static_cast<int>(plan.feet.size());
  plan.foot_positions = matrix("foot_positions", feet3);
  plan.foot_velocities = matrix("foot_velocities", feet3);
  plan.contact_forces = matrix("contact_forces", feet3);
  const Eigen::Index k = plan.q.cols();
  if (!(plan.dt > 0.0)) throw std::invalid_argument(source + ": key 'dt' must be positive");
  if (k < 1) throw std::invalid_argument(source + ": key 'q' has no knots");
  for (const auto* m : {&plan.v, &plan.joint_torques, &plan.foot_positions, &plan.foot_velocities,
                        &plan.contact_forces}) {
    if (m->cols() != k) {
      throw std::invalid_argument(source + ": every matrix needs " + std::to_string(k) +
                                  " knots (as 'q' has)");
    }
  }
  return plan;
}

void SaveJointPlan(const JointPlan& plan, const std::string& path) {
  WriteJsonFile(JointPlanToJson(plan), path);
}

JointPlan LoadJointPlan(const std::string& path) {
  return JointPlanFromJson(ReadJsonFile(path), path);
}

}  // namespace caper::opt
