#include "apps/run_folder/jump_run.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "framework/common/find_resource.h"
#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/jump_task/task_terrain.h"
#include "optimization/plan_io/joint_plan_io.h"
#include "optimization/plan_io/json_io.h"
#include "optimization/plan_io/srb_plan_io.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "systems/planners/full_body_planner.h"

namespace caper::cli {
namespace fs = std::filesystem;
namespace {

// Bump when the plan files' format changes.
constexpr const char* kPlanFormat = "caper-plans-1";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bit: a stable hash for the cache key (std::hash is not stable across builds).
std::string Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string CacheKey(const opt::JumpTask& task, const JumpRunOptions& options,
                     const FullBodyPlannerOptions& planner) {
  std::ostringstream key;
  key.precision(17);
  key << kPlanFormat << "|" << (task.source.empty() ? task.name : ReadFile(task.source)) << "|"
      << ReadFile(a1::A1UrdfPath()) << "|dt " << options.dt << "|knots " << options.knot_scale
      << "|extension " << planner.landing_extension_time << " "
      << planner.max_landing_extension
      // The program itself: a rebuilt caper may optimize differently, so its plans are not reused.
      << "|" << Fnv1a(ReadFile("/proc/self/exe"));
  return Fnv1a(key.str());
}

std::vector<std::string> JointNames() {
  std::vector<std::string> names;
  for (std::string name : a1::A1Parameters{}.JointNames()) {
    names.push_back(name.substr(0, name.size() - std::string("_joint").size()));
  }
  return names;
}

nlohmann::ordered_json SrbSummary(const opt::SrbPlan& plan) {
  const opt::SrbSolveReport& r = plan.report;
  nlohmann::ordered_json j;
  j["status"] = r.success ? "ok" : r.backend_status;
  j["success"] = r.success;
  j["timings_s"] = plan.durations;
  j["solve_time_s"] = r.solve_time_s;
  j["iterations"] = r.iterations;
  j["max_constraint_violation"] = r.max_constraint_violation;
  j["max_so3_error"] = r.max_so3_error;
  return j;
}

nlohmann::ordered_json FullBodySummary(const opt::FullBodyResult& r) {
  const opt::JointPlan& plan = r.plan;
  nlohmann::ordered_json j;
  j["status"] = r.ok() ? "ok" : r.solver.backend_status;
  j["success"] = r.ok();
  j["solve_time_s"] = r.solver.wall_time_s;
  j["iterations"] = r.solver.iterations;
  j["max_torque_nm"] = plan.joint_torques.size() ? plan.joint_torques.cwiseAbs().maxCoeff() : 0.0;
  j["max_joint_speed_rad_s"] =
      plan.v.size() ? plan.v.bottomRows(plan.num_joints()).cwiseAbs().maxCoeff() : 0.0;
  j["knots"] = r.num_knots;
  j["dt_s"] = plan.dt;
  j["derivative_time_s"] = r.evaluation.derivative_s;
  j["value_time_s"] = r.evaluation.value_s;
  j["max_constraint_violation"] = r.solver.max_constraint_violation;
  j["max_dynamics_residual"] = r.max_dynamics_residual;
  return j;
}

std::function<bool(const opt::IterationInfo&)> Progress(const char* stage) {
  return [stage](const opt::IterationInfo& info) {
    std::fprintf(stderr, "\r%s: iteration %4d  objective %12.6g  infeasibility %9.3g", stage,
                 info.iteration, info.objective, info.primal_infeasibility);
    return true;
  };
}

// One CSV: `time` then the named columns, one row per sample of `times`.
void WriteCsv(const std::string& path, const std::vector<std::string>& names,
              const std::vector<double>& times, const Eigen::MatrixXd& columns) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot be written");
  std::fprintf(f, "time");
  for (const std::string& n : names) std::fprintf(f, ",%s", n.c_str());
  std::fprintf(f, "\n");
  for (size_t i = 0; i < times.size(); ++i) {
    std::fprintf(f, "%.6f", times[i]);
    for (Eigen::Index r = 0; r < columns.rows(); ++r) {
      std::fprintf(f, ",%.9g", columns(r, static_cast<Eigen::Index>(i)));
    }
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

std::vector<std::string> Suffixed(const std::vector<std::string>& names, const std::string& s) {
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back(n + s);
  return out;
}

}  // namespace

void WriteJointPlanCsv(const std::string& dir, const opt::JointPlan& plan) {
  const std::vector<std::string> joints = JointNames();
  std::vector<std::string> names{"x", "y", "z", "qx", "qy", "qz", "qw"};
  names.insert(names.end(), joints.begin(), joints.end());
  for (const std::string& n : Suffixed(joints, "_tau")) names.push_back(n);
  std::vector<double> times;
  for (int k = 0; k < plan.num_knots(); ++k) times.push_back(k * plan.dt);
  Eigen::MatrixXd columns(plan.q.rows() + plan.joint_torques.rows(), plan.num_knots());
  columns << plan.q, plan.joint_torques;
  WriteCsv((fs::path(dir) / "joint_plan.csv").string(), names, times, columns);
}

int RunGuarded(const char* command, const std::function<int()>& body) {
  const auto one_line = [](std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');
    return message;
  };
  try {
    return body();
  } catch (const BadInput& e) {
    std::fprintf(stderr, "caper %s: %s\n", command, one_line(e.what()).c_str());
    return 2;
  } catch (const ResourceNotFound& e) {  // a broken install: which path was looked in
    std::fprintf(stderr, "caper %s: %s\n", command, one_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caper %s: %s\n", command, one_line(e.what()).c_str());
    return 1;
  }
}

bool JumpPlans::ok() const {
  return srb.ok() && full_body_summary.contains("success") &&
         full_body_summary["success"].get<bool>();
}

opt::JumpTask LoadTaskOrThrow(const std::string& name_or_path) {
  try {
    return opt::LoadTask(name_or_path);
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
}

void MakeRunDirectory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw BadInput(dir + ": cannot create the output folder (" + error.message() + ")");
  }
}

JumpPlans PlanJump(const opt::JumpTask& task, const JumpRunOptions& options) {
  const fs::path dir(options.out_dir);
  const FullBodyPlannerOptions& planner = options.simulation.pipeline.full_body;
  const std::string key = CacheKey(task, options, planner);
  const fs::path plans_file = dir / "plans.json";
  if (options.use_cache && fs::exists(plans_file)) {
    try {
      const nlohmann::json saved = opt::ReadJsonFile(plans_file.string());
      if (saved.value("key", "") == key) {
        JumpPlans plans;
        plans.srb = opt::LoadSrbPlan((dir / "srb_plan.json").string());
        plans.joint_plan = opt::LoadJointPlan((dir / "joint_plan.json").string());
        plans.srb_summary = saved.at("srb");
        plans.full_body_summary = saved.at("full_body");
        plans.from_cache = true;
        return plans;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "caper: not using the saved plans (%s)\n", e.what());
    }
  }
  if (!task.source.empty()) {
    std::error_code error;
    fs::copy_file(task.source, dir / "task.yaml", fs::copy_options::overwrite_existing, error);
    if (error) throw std::runtime_error((dir / "task.yaml").string() + ": " + error.message());
  }

  JumpPlans plans;
  opt::SrbTimingOptions srb = options.simulation.pipeline.srb;
  srb.knot_scale = options.knot_scale;
  if (options.progress) srb.solver.iteration_callback = Progress("SRB timing");
  plans.srb = opt::SolveSrbTiming(task, srb);
  if (options.progress) std::fprintf(stderr, "\n");
  plans.srb_summary = SrbSummary(plans.srb);
  opt::SaveSrbPlan(plans.srb, (dir / "srb_plan.json").string());
  if (plans.srb.ok()) {
    multibody::UrdfOptions urdf;
    urdf.floating_base = true;
    const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath(), urdf);
    FullBodyPlannerOptions full_body = planner;
    full_body.full_body.dt = options.dt;
    full_body.full_body.solver.max_wall_time_s = options.full_body_max_wall_time_s;
    if (options.progress) full_body.full_body.solver.iteration_callback = Progress("full body");
    const opt::FullBodyResult result = PlanFullBody(model, task, plans.srb, full_body);
    if (options.progress) std::fprintf(stderr, "\n");
    plans.full_body_summary = FullBodySummary(result);
    plans.joint_plan = result.plan;
    opt::SaveJointPlan(plans.joint_plan, (dir / "joint_plan.json").string());
    WriteJointPlanCsv(dir.string(), plans.joint_plan);
  }
  nlohmann::json saved;
  saved["key"] = plans.ok() ? key : "";  // a failed solve is tried again next time
  saved["srb"] = plans.srb_summary;
  saved["full_body"] = plans.full_body_summary;
  opt::WriteJsonFile(saved, plans_file.string());
  return plans;
}

JumpPlans LoadJumpPlans(const std::string& dir, opt::JumpTask* task) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw BadInput(dir + ": no such run folder");
  try {
    *task = opt::LoadTask((d / "task.yaml").string());
    JumpPlans plans;
    plans.srb = opt::LoadSrbPlan((d / "srb_plan.json").string());
    plans.joint_plan = opt::LoadJointPlan((d / "joint_plan.json").string());
    const nlohmann::json saved = opt::ReadJsonFile((d / "plans.json").string());
    plans.srb_summary = opt::JsonGet<nlohmann::json>(saved, "srb", (d / "plans.json").string());
    plans.full_body_summary =
        opt::JsonGet<nlohmann::json>(saved, "full_body", (d / "plans.json").string());
    plans.from_cache = true;
    return plans;
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
}

void WriteSimulationLogs(const std::string& dir, const opt::SrbPlan& srb,
                         const JumpSimulationResult& result) {
  const fs::path d(dir);
  const JumpLogs& logs = result.logs;
  const std::vector<double>& t = logs.state.times();
  const std::vector<std::string> joints = JointNames();
  const std::vector<std::string> feet{"FR", "FL", "RR", "RL"};

  std::vector<std::string> state_names{"x", "y", "z", "qx", "qy", "qz", "qw"};
  state_names.insert(state_names.end(), joints.begin(), joints.end());
  for (const char* n : {"vx", "vy", "vz", "wx", "wy", "wz"}) state_names.push_back(n);
  for (const std::string& n : Suffixed(joints, "_v")) state_names.push_back(n);
  WriteCsv((d / "state.csv").string(), state_names, t, logs.state.values());

  std::vector<std::string> ref_names = Suffixed(joints, "_q_des");
  for (const auto& suffix : {"_v_des", "_tau_des"}) {
    for (const std::string& n : Suffixed(joints, suffix)) ref_names.push_back(n);
  }
  for (const char* n :
       {"com_x_ref", "com_y_ref", "com_z_ref", "qx_ref", "qy_ref", "qz_ref", "qw_ref"}) {
    ref_names.push_back(n);
  }
  const int nj = static_cast<int>(joints.size());
  Eigen::MatrixXd ref(3 * nj + 7, static_cast<Eigen::Index>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    ref.col(c) << logs.q_des.value(static_cast<int>(i)), logs.v_des.value(static_cast<int>(i)),
        logs.tau_des.value(static_cast<int>(i)), Eigen::VectorXd::Zero(7);
    if (srb.num_samples() > 0) {
      const opt::SrbSample s = srb.SampleAt(t[i]);
      ref.col(c).segment<3>(3 * nj) = s.position;
      ref.col(c).tail<4>() = math::RotationToQuaternion(s.rotation);
    }
  }
  WriteCsv((d / "reference.csv").string(), ref_names, t, ref);
  WriteCsv((d / "torque.csv").string(), joints, t, logs.tau.values());
  std::vector<std::string> force_names;
  for (const std::string& f : feet) {
    for (const char* axis : {"_fx", "_fy", "_fz"}) force_names.push_back(f + axis);
  }
  WriteCsv((d / "contact_forces.csv").string(), force_names, t, logs.contact_forces.values());
  std::vector<std::string> mode_names{"mode"};
  mode_names.insert(mode_names.end(), feet.begin(), feet.end());
  Eigen::MatrixXd mode(1 + static_cast<Eigen::Index>(feet.size()),
                       static_cast<Eigen::Index>(t.size()));
  mode << logs.mode.values(), logs.contact.values();
  WriteCsv((d / "mode.csv").string(), mode_names, t, mode);
}

nlohmann::ordered_json WriteSummary(const std::string& dir, const opt::JumpTask& task,
                                    const JumpPlans& plans,
                                    const nlohmann::ordered_json& simulation) {
  const a1::A1Parameters a1;
  nlohmann::ordered_json j;
  j["task"] = task.name;
  j["description"] = task.description;
  j["feet"] = task.feet;
  j["joints"] = JointNames();
  j["limits"] = {{"torque_nm", a1.max_joint_torque}, {"joint_speed_rad_s", a1.max_joint_speed}};
  const auto vec = [](const Eigen::Vector3d& v) {
    return std::vector<double>{v.x(), v.y(), v.z()};
  };
  j["start"] = {{"position", vec(task.start_position)},
                {"rotation_vector", vec(task.start_rotation_vector)}};
  j["target"] = {{"position", vec(task.target_position)},
                 {"rotation_vector", vec(task.target_rotation_vector)}};
  nlohmann::ordered_json platforms = nlohmann::ordered_json::array();
  for (const opt::Platform& p : task.platforms) {
    platforms.push_back({{"name", p.name}, {"center", vec(p.center)}, {"size", vec(p.size)}});
  }
  j["terrain"] = {{"platforms", platforms}};
  j["plans_from_cache"] = plans.from_cache;
  j["srb"] = plans.srb_summary;
  if (!plans.full_body_summary.is_null()) j["full_body"] = plans.full_body_summary;
  if (!simulation.is_null()) j["simulation"] = simulation;
  opt::WriteJsonFile(j, (fs::path(dir) / "summary.json").string());
  return j;
}

}  // namespace caper::cli
