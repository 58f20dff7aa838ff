#include "apps/run_folder/jump_run.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "apps/run_folder/run_folder_plan_cache.h"
#include "framework/common/atomic_file.h"
#include "framework/common/find_resource.h"
#include "framework/common/version.h"
#include "framework/math/so3.h"
#include "models/a1/a1_model.h"
#include "models/a1/a1_parameters.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/jump_task/jump_task_validator.h"
#include "optimization/jump_task/jump_task_writer.h"
#include "optimization/plan_io/joint_plan_io.h"
#include "optimization/plan_io/json_io.h"
#include "optimization/plan_io/srb_plan_io.h"

namespace caper::cli {
namespace fs = std::filesystem;
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> JointNames() {
  std::vector<std::string> names;
  for (std::string name : a1::A1Parameters{}.JointNames()) {
    names.push_back(name.substr(0, name.size() - std::string("_joint").size()));
  }
  return names;
}

// Solver progress on one updating stderr line, a new line when the stage changes and at the end.
class ProgressLine {
 public:
  std::function<bool(const opt::IterationInfo&)> Stage(const char* stage) {
    return [this, stage](const opt::IterationInfo& info) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (stage_ != nullptr && stage_ != stage) std::fprintf(stderr, "\n");
      stage_ = stage;
      std::fprintf(stderr, "\r%s: iteration %4d  objective %12.6g  infeasibility %9.3g", stage,
                   info.iteration, info.objective, info.primal_infeasibility);
      return true;
    };
  }
  ~ProgressLine() {
    if (stage_ != nullptr) std::fprintf(stderr, "\n");
  }

 private:
  std::mutex mutex_;
  const char* stage_ = nullptr;
};

// One CSV: `time` then the named columns, one row per sample of `times`; written atomically.
void WriteCsv(const std::string& path, const std::vector<std::string>& names,
              const std::vector<double>& times, const Eigen::MatrixXd& columns) {
  std::string text = "time";
  for (const std::string& n : names) text += "," + n;
  text += "\n";
  char number[32];
  for (size_t i = 0; i < times.size(); ++i) {
    std::snprintf(number, sizeof(number), "%.6f", times[i]);
    text += number;
    for (Eigen::Index r = 0; r < columns.rows(); ++r) {
      std::snprintf(number, sizeof(number), ",%.9g", columns(r, static_cast<Eigen::Index>(i)));
      text += number;
    }
    text += "\n";
  }
  WriteFileAtomically(path, text);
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
  LockRunDirectory(dir);
}

void LockRunDirectory(const std::string& dir) {
  static std::mutex mutex;
  static std::set<std::string> held;
  std::error_code error;
  const std::string key = fs::weakly_canonical(dir, error).string();
  const std::lock_guard<std::mutex> guard(mutex);
  if (held.count(key) != 0) return;
  const std::string path = (fs::path(dir) / ".caper.lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw BadInput(path + ": cannot create the folder's lock (" + std::strerror(errno) + ")");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw BadInput(dir +
                   ": another caper process is writing this folder; wait for it to finish or "
                   "choose another --out");
  }
  held.insert(key);  // the descriptor stays open: the lock is held until the process ends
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
  j["from_cache"] = r.from_cache;
  return j;
}

nlohmann::ordered_json FullBodySummary(const opt::JointPlan& plan) {
  if (plan.num_knots() == 0) return nullptr;
  const opt::FullBodySolveReport& r = plan.report;
  nlohmann::ordered_json j;
  j["status"] = r.status;
  j["success"] = plan.ok();
  if (!plan.ok()) j["failure"] = r.failure;
  j["solve_time_s"] = r.solve_time_s;
  j["iterations"] = r.iterations;
  j["max_torque_nm"] = plan.joint_torques.size() ? plan.joint_torques.cwiseAbs().maxCoeff() : 0.0;
  j["max_joint_speed_rad_s"] =
      plan.v.size() ? plan.v.bottomRows(plan.num_joints()).cwiseAbs().maxCoeff() : 0.0;
  j["knots"] = plan.num_knots();
  j["dt_s"] = plan.dt;
  j["derivative_time_s"] = r.derivative_time_s;
  j["value_time_s"] = r.value_time_s;
  j["max_constraint_violation"] = r.max_constraint_violation;
  j["max_dynamics_residual"] = r.max_dynamics_residual;
  j["from_cache"] = r.from_cache;
  return j;
}

nlohmann::ordered_json PlanPhysicsJson(const opt::PlanPhysics& physics) {
  nlohmann::ordered_json j;
  j["ok"] = physics.ok;
  j["max_vertical_error"] = physics.max_vertical_error;
  j["max_horizontal_acceleration_m_s2"] = physics.max_horizontal_acceleration;
  j["max_angular_momentum_drift"] = physics.max_angular_momentum_drift;
  j["max_stance_force_error"] = physics.max_stance_force_error;
  j["max_stance_angular_error"] = physics.max_stance_angular_error;
  j["flights"] = nlohmann::ordered_json::array();
  for (const opt::FlightPhysics& f : physics.flights) {
    j["flights"].push_back(
        {{"knots", {f.first_knot, f.last_knot}},
         {"com_acceleration_m_s2",
          {f.com_acceleration.x(), f.com_acceleration.y(), f.com_acceleration.z()}},
         {"com_fit_residual_m", f.com_fit_residual_m},
         {"angular_momentum_nms",
          {f.angular_momentum.x(), f.angular_momentum.y(), f.angular_momentum.z()}},
         {"angular_momentum_drift", f.angular_momentum_drift}});
  }
  return j;
}

JumpSimulationOptions RunSimulationOptions(const JumpRunOptions& options) {
  JumpSimulationOptions simulation = options.simulation;
  simulation.pipeline.srb.knot_scale = options.knot_scale;
  opt::FullBodyOptions& full_body = simulation.pipeline.full_body.full_body;
  full_body.dt = options.dt;
  full_body.solver.max_wall_time_s = options.full_body_max_wall_time_s;
  return simulation;
}

JumpRun RunJump(const opt::JumpTask& task, const JumpRunOptions& options, bool simulate) {
  const fs::path dir(options.out_dir);
  // The task as the run read it: the file itself (with its comments), or the task written out.
  if (!task.source.empty()) {
    WriteFileAtomically((dir / "task.yaml").string(), ReadFile(task.source));
  } else {
    WriteFileAtomically((dir / "task.yaml").string(), opt::JumpTaskToYaml(task));
  }
  auto cache = std::make_shared<RunFolderPlanCache>(options.out_dir, options.use_cache);
  JumpSimulationOptions simulation = RunSimulationOptions(options);
  simulation.pipeline.plan_cache = cache;
  std::optional<ProgressLine> progress;
  if (options.progress) {
    progress.emplace();
    simulation.pipeline.srb.solver.iteration_callback = progress->Stage("SRB timing");
    simulation.pipeline.full_body.full_body.solver.iteration_callback =
        progress->Stage("full body");
  }
  JumpSimulation jump(task, simulation);
  JumpRun run;
  try {
    run.plans.srb = jump.srb_plan();
    run.plans.joint_plan = jump.joint_plan();
  } catch (const std::runtime_error& e) {
    // A failed solve: the planners stored what they had (the failed plan) in the folder.
    run.plans.failure = e.what();
    if (const std::optional<opt::SrbPlan> srb = cache->last_srb_plan()) run.plans.srb = *srb;
    const std::optional<opt::JointPlan> joint = cache->last_joint_plan();
    if (run.plans.srb.ok() && joint) run.plans.joint_plan = *joint;
  }
  progress.reset();
  if (simulate && run.plans.ok()) run.simulation = jump.Run();
  return run;
}

JumpPlans LoadJumpPlans(const std::string& dir, opt::JumpTask* task) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw BadInput(dir + ": no such run folder");
  try {
    *task = opt::LoadTask((d / "task.yaml").string());
    JumpPlans plans;
    plans.srb = opt::LoadSrbPlan((d / "srb_plan.json").string());
    plans.joint_plan = opt::LoadJointPlan((d / "joint_plan.json").string());
    // The three files must be of one run: a run into this folder that was cut short may have
    // replaced one of them and not the others.
    const auto mismatch = [&](const std::string& file, const std::string& what) {
      return BadInput((d / file).string() + ": " + what +
                      " (files of different runs: run the task again into this folder)");
    };
    if (plans.srb.task_name != task->name) {
      throw mismatch("srb_plan.json", "is the plan of task '" + plans.srb.task_name +
                                          "', task.yaml is '" + task->name + "'");
    }
    if (plans.joint_plan.task != task->name) {
      throw mismatch("joint_plan.json", "is the plan of task '" + plans.joint_plan.task +
                                            "', task.yaml is '" + task->name + "'");
    }
    if (plans.srb.ok() && plans.joint_plan.ok() && plans.joint_plan.num_knots() > 1) {
      // Each phase's knots round its SRB duration to the phase's step, so the plan may differ
      // from the phases' sum by half a step a phase (the task's step, or the plan's where a
      // caller's --dt set one for every phase).
      const std::vector<double> steps = opt::FullBodyKnotSteps(*task);
      double srb_duration = 0.0, tolerance = 1e-9;
      for (std::size_t i = 0; i < plans.srb.durations.size(); ++i) {
        srb_duration += plans.srb.durations[i];
        tolerance += 0.5 * std::max(plans.joint_plan.dt, i < steps.size() ? steps[i] : 0.0);
      }
      if (std::abs(plans.joint_plan.duration() - srb_duration) > tolerance) {
        throw mismatch("joint_plan.json", "lasts " + std::to_string(plans.joint_plan.duration()) +
                                              " s, the SRB plan's phases " +
                                              std::to_string(srb_duration) + " s");
      }
    }
    plans.srb.report.from_cache = true;
    plans.joint_plan.report.from_cache = true;
    if (!plans.srb.ok()) plans.failure = (d / "srb_plan.json").string() + ": the plan failed";
    if (!plans.joint_plan.ok()) {
      plans.failure = (d / "joint_plan.json").string() + ": " + plans.joint_plan.report.failure;
    }
    return plans;
  } catch (const BadInput&) {
    throw;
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
  j["caper_version"] = std::string(CaperVersion());
  j["source_revision"] = std::string(CaperSourceRevision());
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
  j["plans_from_cache"] = plans.from_cache();
  j["srb"] = SrbSummary(plans.srb);
  if (plans.full_body_ran()) {
    j["full_body"] = FullBodySummary(plans.joint_plan);
    // The plant's contact points: each foot sphere's lowest point.
    opt::PlanContactPoints contacts;
    for (const std::string& foot : plans.joint_plan.feet)
      contacts.foot_frames.push_back(foot + "_foot");
    contacts.depth = a1.foot_radius;
    j["full_body"]["physics"] =
        PlanPhysicsJson(opt::CheckPlanPhysics(a1::A1Model(), plans.joint_plan, contacts));
  }
  if (!plans.ok()) j["planning_failure"] = plans.failure;
  if (!simulation.is_null()) j["simulation"] = simulation;
  opt::WriteJsonFile(j, (fs::path(dir) / "summary.json").string());
  return j;
}

}  // namespace caper::cli
