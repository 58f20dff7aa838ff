#include "optimization/plan_io/srb_plan_io.h"

#include <stdexcept>
#include <vector>

#include "optimization/plan_io/json_io.h"

namespace caper::opt {
namespace {

// Per-sample 3 × n blocks stacked as one column each (3n rows).
Eigen::MatrixXd Stack(const std::vector<Eigen::Matrix3Xd>& blocks, int n) {
  Eigen::MatrixXd m(3 * n, static_cast<Eigen::Index>(blocks.size()));
  for (size_t i = 0; i < blocks.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) = blocks[i].reshaped();
  return m;
}

std::vector<Eigen::Matrix3Xd> Unstack(const Eigen::MatrixXd& m, int n) {
  std::vector<Eigen::Matrix3Xd> blocks;
  for (Eigen::Index i = 0; i < m.cols(); ++i) blocks.push_back(m.col(i).reshaped(3, n));
  return blocks;
}

SolverStatus StatusFromString(const std::string& name, const std::string& source) {
  for (const SolverStatus s :
       {SolverStatus::kSolved, SolverStatus::kAcceptable, SolverStatus::kInfeasible,
        SolverStatus::kMaxIterations, SolverStatus::kMaxTime, SolverStatus::kUserStop,
        SolverStatus::kNumericalFailure, SolverStatus::kInvalidProblem}) {
    if (name == ToString(s)) return s;
  }
  throw std::invalid_argument(source + ": key 'report.status': unknown status '" + name + "'");
}

}  // namespace

nlohmann::json SrbPlanToJson(const SrbPlan& plan) {
  const int n = static_cast<int>(plan.feet.size());
  Eigen::MatrixXd rotation(9, plan.num_samples());
  for (int i = 0; i < plan.num_samples(); ++i) rotation.col(i) = plan.rotation[i].reshaped();
  const SrbSolveReport& r = plan.report;
  return {{"task", plan.task_name},
          {"feet", plan.feet},
          {"phase_names", plan.phase_names},
          {"durations", plan.durations},
          {"phase_start_times", plan.phase_start_times},
          {"stance_feet", plan.stance_feet},
          {"sample_rate_hz", plan.sample_rate_hz},
          {"times", plan.times},
          {"position", MatrixToJson(plan.position)},
          {"velocity", MatrixToJson(plan.velocity)},
          {"rotation", MatrixToJson(rotation)},
          {"angular_velocity", MatrixToJson(plan.angular_velocity)},
          {"foot_positions", MatrixToJson(Stack(plan.foot_positions, n))},
          {"forces", MatrixToJson(Stack(plan.forces, n))},
          {"report",
           {{"status", ToString(r.status)},
            {"backend_status", r.backend_status},
            {"success", r.success},
            {"iterations", r.iterations},
            {"solve_time_s", r.solve_time_s},
            {"objective", r.objective},
            {"max_constraint_violation", r.max_constraint_violation},
            {"max_so3_error", r.max_so3_error},
            {"so3_ok", r.so3_ok}}}};
}

SrbPlan SrbPlanFromJson(const nlohmann::json& j, const std::string& source) {
  SrbPlan plan;
  plan.task_name = JsonGet<std::string>(j, "task", source);
  plan.feet = JsonGet<std::vector<std::string>>(j, "feet", source);
  plan.phase_names = JsonGet<std::vector<std::string>>(j, "phase_names", source);
  plan.durations = JsonGet<std::vector<double>>(j, "durations", source);
  plan.phase_start_times = JsonGet<std::vector<double>>(j, "phase_start_times", source);
  plan.stance_feet = JsonGet<std::vector<std::vector<std::string>>>(j, "stance_feet", source);
  plan.sample_rate_hz = JsonGet<double>(j, "sample_rate_hz", source);
  plan.times = JsonGet<std::vector<double>>(j, "times", source);
  const int n = static_cast<int>(plan.feet.size());
  const auto samples = static_cast<Eigen::Index>(plan.times.size());
  const auto matrix = [&](const char* key, int rows) {
    if (!j.contains(key)) throw std::invalid_argument(source + ": key '" + key + "' is missing");
    Eigen::MatrixXd m = MatrixFromJson(j[key], source + ": key '" + key + "'", rows);
    if (m.cols() != samples) {
      throw std::invalid_argument(source + ": key '" + key + "' needs " + std::to_string(samples) +
                                  " samples (as 'times' has)");
    }
    return m;
  };
  plan.position = matrix("position", 3);
  plan.velocity = matrix("velocity", 3);
  const Eigen::MatrixXd rotation = matrix("rotation", 9);
  for (Eigen::Index i = 0; i < samples; ++i)
    plan.rotation.push_back(rotation.col(i).reshaped(3, 3));
  plan.angular_velocity = matrix("angular_velocity", 3);
  plan.foot_positions = Unstack(matrix("foot_positions", 3 * n), n);
  plan.forces = Unstack(matrix("forces", 3 * n), n);
  if (plan.durations.size() != plan.stance_feet.size() ||
      plan.durations.size() != plan.phase_start_times.size()) {
    throw std::invalid_argument(source +
                                ": keys 'durations', 'phase_start_times' and 'stance_feet' need "
                                "one entry per phase");
  }
  const nlohmann::json report = j.contains("report") ? j["report"] : nlohmann::json();
  const std::string where = source + ": report";
  SrbSolveReport& r = plan.report;
  r.status = StatusFromString(JsonGet<std::string>(report, "status", where), source);
  r.backend_status = JsonGet<std::string>(report, "backend_status", where);
  r.success = JsonGet<bool>(report, "success", where);
  r.iterations = JsonGet<int>(report, "iterations", where);
  r.solve_time_s = JsonGet<double>(report, "solve_time_s", where);
  r.objective = JsonGet<double>(report, "objective", where);
  r.max_constraint_violation = JsonGet<double>(report, "max_constraint_violation", where);
  r.max_so3_error = JsonGet<double>(report, "max_so3_error", where);
  r.so3_ok = JsonGet<bool>(report, "so3_ok", where);
  return plan;
}

void SaveSrbPlan(const SrbPlan& plan, const std::string& path) {
  WriteJsonFile(SrbPlanToJson(plan), path);
}

SrbPlan LoadSrbPlan(const std::string& path) { return SrbPlanFromJson(ReadJsonFile(path), path); }

}  // namespace caper::opt
