#include "optimization/jump_task/jump_task_validator.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"

namespace caper::opt {
namespace {

std::string Num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string Indexed(const std::string& key, size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The first repeated name, or "".
std::string Duplicate(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (!seen.insert(n).second) return n;
  }
  return "";
}

std::string SurfaceName(const JumpTask& task, int index) {
  if (index < 0) return "the ground";
  return "platform '" + task.platforms[index].name + "'";
}

bool InsideBox(const Platform& p, const Eigen::Vector3d& x) {
  return ((x - p.center).cwiseAbs() - 0.5 * p.size).maxCoeff() < 0.0;
}

std::optional<JumpTaskProblem> CheckSchedule(const JumpTask& task) {
  if (task.phases.empty()) return JumpTaskProblem{"schedule", "must have at least one phase"};
  double sum_min = 0.0;
  double sum_max = 0.0;
  for (size_t i = 0; i < task.phases.size(); ++i) {
    const ContactPhase& ph = task.phases[i];
    const std::string key = Indexed("schedule", i);
    if (ph.knots < 1 || ph.knots > kMaxPhaseKnots) {
      return JumpTaskProblem{key + ".knots", "must be in [1, " + std::to_string(kMaxPhaseKnots) +
                                                 "], got " + std::to_string(ph.knots)};
    }
    for (size_t j = 0; j < i; ++j) {
      if (task.phases[j].name == ph.name) {
        return JumpTaskProblem{key + ".name", "phase '" + ph.name + "' is named twice"};
      }
    }
    if (!(ph.min_duration > 0.0)) {
      return JumpTaskProblem{key + ".duration", "minimum must be > 0, got " + Num(ph.min_duration)};
    }
    if (!(ph.min_duration <= ph.max_duration)) {
      return JumpTaskProblem{key + ".duration", "minimum " + Num(ph.min_duration) +
                                                    " exceeds maximum " + Num(ph.max_duration)};
    }
    if (!(ph.initial_duration >= ph.min_duration && ph.initial_duration <= ph.max_duration)) {
      return JumpTaskProblem{key + ".initial", "must be in [" + Num(ph.min_duration) + ", " +
                                                   Num(ph.max_duration) + "], got " +
                                                   Num(ph.initial_duration)};
    }
    for (size_t j = 0; j < ph.stance_feet.size(); ++j) {
      if (!Contains(task.feet, ph.stance_feet[j])) {
        return JumpTaskProblem{Indexed(key + ".feet", j),
                               "'" + ph.stance_feet[j] + "' is not one of the task's feet"};
      }
    }
    const std::string dup = Duplicate(ph.stance_feet);
    if (!dup.empty()) return JumpTaskProblem{key + ".feet", "foot '" + dup + "' listed twice"};
    sum_min += ph.min_duration;
    sum_max += ph.max_duration;
  }
  if (task.phases.front().stance_feet.empty()) {
    return JumpTaskProblem{"schedule[0].feet", "the first phase must have feet on the ground"};
  }
  if (!task.phases.back().stance_feet.empty()) {
    return JumpTaskProblem{Indexed("schedule", task.phases.size() - 1) + ".feet",
                           "the last phase must be a flight phase (no feet)"};
  }
  if (!(task.min_total_time > 0.0) || !(task.min_total_time <= task.max_total_time) ||
      !(task.max_total_time <= kMaxTotalTime)) {
    return JumpTaskProblem{
        "total_time", "must be [min, max] with 0 < min <= max <= " + Num(kMaxTotalTime) +
                          ", got [" + Num(task.min_total_time) + ", " + Num(task.max_total_time) +
                          "]"};
  }
  if (sum_min > task.max_total_time) {
    return JumpTaskProblem{"total_time", "maximum " + Num(task.max_total_time) +
                                             " is below the sum of the phase minima " +
                                             Num(sum_min)};
  }
  if (sum_max < task.min_total_time) {
    return JumpTaskProblem{"total_time", "minimum " + Num(task.min_total_time) +
                                             " is above the sum of the phase maxima " +
                                             Num(sum_max)};
  }
  return std::nullopt;
}

std::optional<JumpTaskProblem> CheckScalars(const JumpTask& task) {
  if (!(task.friction > 0.0)) {
    return JumpTaskProblem{"friction", "must be > 0, got " + Num(task.friction)};
  }
  if (!(task.min_normal_force >= 0.0)) {
    return JumpTaskProblem{"normal_force",
                           "minimum must be >= 0, got " + Num(task.min_normal_force)};
  }
  if (!(task.min_normal_force <= task.max_normal_force)) {
    return JumpTaskProblem{"normal_force", "minimum " + Num(task.min_normal_force) +
                                               " exceeds maximum " + Num(task.max_normal_force)};
  }
  if (!(task.min_body_clearance >= 0.0)) {
    return JumpTaskProblem{"clearance.body", "must be >= 0, got " + Num(task.min_body_clearance)};
  }
  if (!(task.min_foot_clearance >= 0.0)) {
    return JumpTaskProblem{"clearance.foot", "must be >= 0, got " + Num(task.min_foot_clearance)};
  }
  const SrbWeights& w = task.srb_weights;
  if (!(w.angular_velocity >= 0.0))
    return JumpTaskProblem{"weights.angular_velocity", "must be >= 0"};
  if (!(w.force >= 0.0)) return JumpTaskProblem{"weights.force", "must be >= 0"};
  if (!(w.rotation >= 0.0)) return JumpTaskProblem{"weights.rotation", "must be >= 0"};
  if (!(w.touchdown_velocity >= 0.0) || !std::isfinite(w.touchdown_velocity)) {
    return JumpTaskProblem{"weights.touchdown_velocity", "must be finite and >= 0"};
  }
  const FullBodySettings& fb = task.full_body;
  if (fb.pre_landing_knots < 0) {
    return JumpTaskProblem{"full_body.pre_landing_knots",
                           "must be >= 0, got " + std::to_string(fb.pre_landing_knots)};
  }
  if (!(fb.weight_configuration >= 0.0)) {
    return JumpTaskProblem{"full_body.weights.configuration", "must be >= 0"};
  }
  if (!(fb.weight_torque >= 0.0))
    return JumpTaskProblem{"full_body.weights.torque", "must be >= 0"};
  if (!(fb.weight_terminal >= 0.0)) {
    return JumpTaskProblem{"full_body.weights.terminal", "must be >= 0"};
  }
  if (!(fb.min_normal_force >= 0.0)) {
    return JumpTaskProblem{"full_body.min_normal_force", "must be >= 0"};
  }
  for (const auto& [key, fraction] : {std::pair{"full_body.effort_fraction", fb.effort_fraction},
                                      std::pair{"full_body.speed_fraction", fb.speed_fraction}}) {
    if (!(fraction > 0.0 && fraction <= 1.0)) {
      return JumpTaskProblem{key, "must be in (0, 1], got " + Num(fraction)};
    }
  }
  if (!IsFullBodyKnotStep(fb.dt)) {
    return JumpTaskProblem{"full_body.dt",
                           "must be in " + FullBodyKnotStepRange() + ", got " + Num(fb.dt)};
  }
  std::set<std::string> stepped;
  for (const auto& [phase, step] : fb.phase_dt) {
    const std::string key = "full_body.phase_dt." + phase;
    const bool known = std::any_of(task.phases.begin(), task.phases.end(),
                                   [&](const ContactPhase& p) { return p.name == phase; });
    if (!known) return JumpTaskProblem{key, "no schedule phase is named '" + phase + "'"};
    if (!stepped.insert(phase).second) return JumpTaskProblem{key, "given twice"};
    if (!IsFullBodyKnotStep(step)) {
      return JumpTaskProblem{key, "must be in " + FullBodyKnotStepRange() + ", got " + Num(step)};
    }
  }
  // The plan is written at the smallest step; the others must put their knots on its grid.
  const std::vector<double> steps = FullBodyKnotSteps(task);
  if (steps.empty()) return std::nullopt;
  const double finest = *std::min_element(steps.begin(), steps.end());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double ratio = steps[i] / finest;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      const std::string phase = task.phases[i].name;
      return JumpTaskProblem{stepped.count(phase) ? "full_body.phase_dt." + phase : "full_body.dt",
                             "knot step " + Num(steps[i]) + " s of phase '" + phase +
                                 "' is not a multiple of the smallest, " + Num(finest) + " s"};
    }
  }
  // The pre-landing knots are among the plan's knot intervals, of which there are at most the
  // phases' longest durations over their steps.
  double max_intervals = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    max_intervals += std::ceil(task.phases[i].max_duration / steps[i]);
  }
  if (fb.pre_landing_knots >= max_intervals) {
    return JumpTaskProblem{"full_body.pre_landing_knots",
                           "must be below the plan's knot intervals (at most " +
                               Num(max_intervals) + " at the longest phases), got " +
                               std::to_string(fb.pre_landing_knots)};
  }
  return std::nullopt;
}

// The feet, placed at their workspace centers from a COM pose, must stand on the surface under the
// COM and reach it.
std::optional<JumpTaskProblem> CheckFeetOnSurface(const JumpTask& task, const std::string& key,
                                                  const Eigen::Vector3d& com,
                                                  const Eigen::Vector3d& rotation_vector) {
  const int surface = SurfaceIndexAt(task, com.x(), com.y());
  const double height = TerrainHeightAt(task, com.x(), com.y());
  const Eigen::Matrix3d rotation = math::Exp(rotation_vector);
  for (const FootWorkspace& ws : task.foot_workspaces) {
    const Eigen::Vector3d foot = com + rotation * ws.center;
    const int under = SurfaceIndexAt(task, foot.x(), foot.y());
    if (under != surface) {
      return JumpTaskProblem{key, "foot " + ws.foot + " at (" + Num(foot.x()) + ", " +
                                      Num(foot.y()) + ") is over " + SurfaceName(task, under) +
                                      ", not " + SurfaceName(task, surface) + " under the COM"};
    }
    if (std::abs(foot.z() - height) > ws.radius) {
      return JumpTaskProblem{key, "foot " + ws.foot + " cannot reach " +
                                      SurfaceName(task, surface) + " at height " + Num(height) +
                                      " from its workspace (center height " + Num(foot.z()) +
                                      ", radius " + Num(ws.radius) + ")"};
    }
  }
  return std::nullopt;
}

std::optional<JumpTaskProblem> CheckGeometry(const JumpTask& task) {
  std::vector<std::string> names;
  for (size_t i = 0; i < task.platforms.size(); ++i) {
    const Platform& p = task.platforms[i];
    if (!(p.size.minCoeff() > 0.0)) {
      return JumpTaskProblem{Indexed("platforms", i) + ".size",
                             "every extent must be > 0, got [" + Num(p.size.x()) + ", " +
                                 Num(p.size.y()) + ", " + Num(p.size.z()) + "]"};
    }
    names.push_back(p.name);
  }
  const std::string dup = Duplicate(names);
  if (!dup.empty()) return JumpTaskProblem{"platforms", "platform '" + dup + "' listed twice"};

  std::vector<std::string> ws_feet;
  for (size_t i = 0; i < task.foot_workspaces.size(); ++i) {
    const FootWorkspace& ws = task.foot_workspaces[i];
    const std::string key = Indexed("foot_workspaces", i);
    if (!Contains(task.feet, ws.foot)) {
      return JumpTaskProblem{key + ".foot", "'" + ws.foot + "' is not one of the task's feet"};
    }
    if (!(ws.radius > 0.0)) {
      return JumpTaskProblem{key + ".radius", "must be > 0, got " + Num(ws.radius)};
    }
    ws_feet.push_back(ws.foot);
  }
  const std::string ws_dup = Duplicate(ws_feet);
  if (!ws_dup.empty()) {
    return JumpTaskProblem{"foot_workspaces", "foot '" + ws_dup + "' listed twice"};
  }
  if (!ws_feet.empty() && ws_feet.size() != task.feet.size()) {
    return JumpTaskProblem{"foot_workspaces", "must give every foot or none"};
  }

  const struct {
    const char* key;
    const Eigen::Vector3d& position;
    const Eigen::Vector3d& rotation_vector;
  } poses[] = {{"start", task.start_position, task.start_rotation_vector},
               {"target", task.target_position, task.target_rotation_vector}};
  for (const auto& pose : poses) {
    const std::string key = std::string(pose.key) + ".position";
    for (const Platform& p : task.platforms) {
      if (InsideBox(p, pose.position)) {
        return JumpTaskProblem{key, "is inside platform '" + p.name + "'"};
      }
    }
    const double height =
        pose.position.z() - TerrainHeightAt(task, pose.position.x(), pose.position.y());
    if (height < task.min_body_clearance) {
      return JumpTaskProblem{key, "COM is " + Num(height) +
                                      " above the terrain, below the body "
                                      "clearance " +
                                      Num(task.min_body_clearance)};
    }
    if (auto problem = CheckFeetOnSurface(task, key, pose.position, pose.rotation_vector)) {
      return problem;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string FullBodyKnotStepRange() {
  return "[" + Num(kMinFullBodyKnotStep) + ", " + Num(kMaxFullBodyKnotStep) + "] s";
}

int SurfaceIndexAt(const JumpTask& task, double x, double y) {
  int best = -1;
  double best_top = 0.0;
  for (size_t i = 0; i < task.platforms.size(); ++i) {
    const Platform& p = task.platforms[i];
    const bool over = std::abs(x - p.center.x()) <= 0.5 * p.size.x() &&
                      std::abs(y - p.center.y()) <= 0.5 * p.size.y();
    if (over && (best < 0 || p.top() > best_top)) {
      best = static_cast<int>(i);
      best_top = p.top();
    }
  }
  // A box sunk below the ground plane is not a surface one can stand on.
  return best_top > 0.0 ? best : -1;
}

double TerrainHeightAt(const JumpTask& task, double x, double y) {
  const int i = SurfaceIndexAt(task, x, y);
  return i < 0 ? 0.0 : task.platforms[i].top();
}

std::vector<double> FullBodyKnotSteps(const JumpTask& task) {
  std::vector<double> steps;
  for (const ContactPhase& phase : task.phases) {
    double step = task.full_body.dt;
    for (const auto& [name, value] : task.full_body.phase_dt) {
      if (name == phase.name) step = value;
    }
    steps.push_back(step);
  }
  return steps;
}

const std::vector<KnownRobot>& KnownRobots() {
  static const std::vector<KnownRobot> robots = [] {
    const a1::A1Parameters a1;
    KnownRobot robot{"a1", {}, a1::A1Parameters::kNumJoints};
    for (const std::string_view leg : a1.leg_names) robot.feet.emplace_back(leg);
    return std::vector<KnownRobot>{robot};
  }();
  return robots;
}

std::optional<JumpTaskProblem> FindJumpTaskProblem(const JumpTask& task) {
  if (task.name.empty()) return JumpTaskProblem{"name", "must not be empty"};
  const bool plain_name =
      task.name.size() <= 100 && task.name.front() != '.' &&
      std::all_of(task.name.begin(), task.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!plain_name) {
    return JumpTaskProblem{"name", "'" + task.name +
                                       "' must be a plain file name (letters, digits, _ - ., "
                                       "not starting with '.', at most 100 characters)"};
  }
  const std::vector<KnownRobot>& robots = KnownRobots();
  const auto robot = std::find_if(robots.begin(), robots.end(),
                                  [&](const KnownRobot& r) { return r.name == task.robot; });
  if (robot == robots.end()) {
    std::string known;
    for (const KnownRobot& r : robots) known += (known.empty() ? "" : ", ") + r.name;
    return JumpTaskProblem{"robot", "unknown robot '" + task.robot + "' (known: " + known + ")"};
  }
  if (task.feet.empty()) return JumpTaskProblem{"feet", "must name at least one foot"};
  for (size_t i = 0; i < task.feet.size(); ++i) {
    if (!Contains(robot->feet, task.feet[i])) {
      std::string known;
      for (const std::string& f : robot->feet) known += (known.empty() ? "" : ", ") + f;
      return JumpTaskProblem{Indexed("feet", i), "'" + task.feet[i] + "' is not a foot of the " +
                                                     robot->name + " (" + known + ")"};
    }
  }
  const std::string dup = Duplicate(task.feet);
  if (!dup.empty()) return JumpTaskProblem{"feet", "foot '" + dup + "' listed twice"};
  const std::vector<double>& angles = task.full_body.final_joint_angles;
  if (!angles.empty() && angles.size() != static_cast<size_t>(robot->actuated_joints)) {
    return JumpTaskProblem{"full_body.final_joint_angles",
                           "needs " + std::to_string(robot->actuated_joints) + " entries (the " +
                               robot->name + "'s joints), got " + std::to_string(angles.size())};
  }
  if (auto p = CheckSchedule(task)) return p;
  if (auto p = CheckScalars(task)) return p;
  if (auto p = CheckGeometry(task)) return p;
  return std::nullopt;
}

void ValidateJumpTask(const JumpTask& task) {
  if (auto problem = FindJumpTaskProblem(task)) {
    const std::string where = task.source.empty() ? "task '" + task.name + "'" : task.source;
    throw std::invalid_argument(where + ": " + problem->key + ": " + problem->message);
  }
}

}  // namespace caper::opt
