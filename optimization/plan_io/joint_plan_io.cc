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
          {"contact_forces", MatrixToJson(plan.contact_forces)},
          {"report",
           {{"failure", plan.report.failure},
            {"status", plan.report.status},
            {"solve_time_s", plan.report.solve_time_s},
            {"iterations", plan.report.iterations},
            {"objective", plan.report.objective},
            {"max_constraint_violation", plan.report.max_constraint_violation},
            {"max_dynamics_residual", plan.report.max_dynamics_residual},
            {"derivative_time_s", plan.report.derivative_time_s},
            {"value_time_s", plan.report.value_time_s}}}};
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
  const nlohmann::json report = JsonGet<nlohmann::json>(j, "report", source);
  const std::string where = source + ": report";
  FullBodySolveReport& r = plan.report;
  r.failure = JsonGet<std::string>(report, "failure", where);
  r.status = JsonGet<std::string>(report, "status", where);
  r.solve_time_s = JsonGet<double>(report, "solve_time_s", where);
  r.iterations = JsonGet<int>(report, "iterations", where);
  r.objective = JsonGet<double>(report, "objective", where);
  r.max_constraint_violation = JsonGet<double>(report, "max_constraint_violation", where);
  r.max_dynamics_residual = JsonGet<double>(report, "max_dynamics_residual", where);
  r.derivative_time_s = JsonGet<double>(report, "derivative_time_s", where);
  r.value_time_s = JsonGet<double>(report, "value_time_s", where);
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
