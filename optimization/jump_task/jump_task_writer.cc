#include "optimization/jump_task/jump_task_writer.h"

#include <charconv>
#include <system_error>

#include <yaml-cpp/yaml.h>

namespace caper::opt {
namespace {

// The shortest text that reads back as the same double (std::to_chars' guarantee).
std::string Exact(double x) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return error == std::errc() ? std::string(buffer, end) : std::string(".nan");
}

void Numbers(YAML::Emitter& out, const double* x, int n) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < n; ++i) out << Exact(x[i]);
  out << YAML::EndSeq;
}

void Vector3(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value;
  Numbers(out, v.data(), 3);
}

void Range(YAML::Emitter& out, const char* key, double lo, double hi) {
  const double range[2] = {lo, hi};
  out << YAML::Key << key << YAML::Value;
  Numbers(out, range, 2);
}

void Strings(YAML::Emitter& out, const char* key, const std::vector<std::string>& names) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& n : names) out << n;
  out << YAML::EndSeq;
}

void Pose(YAML::Emitter& out, const char* key, const Eigen::Vector3d& position,
          const Eigen::Vector3d& rotation_vector) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  Vector3(out, "position", position);
  Vector3(out, "rotation_vector", rotation_vector);
  out << YAML::EndMap;
}

}  // namespace

std::string JumpTaskToYaml(const JumpTask& t) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << t.name;
  out << YAML::Key << "description" << YAML::Value << t.description;
  out << YAML::Key << "robot" << YAML::Value << t.robot;
  Strings(out, "feet", t.feet);
  Pose(out, "start", t.start_position, t.start_rotation_vector);
  Pose(out, "target", t.target_position, t.target_rotation_vector);
  out << YAML::Key << "platforms" << YAML::Value << YAML::BeginSeq;
  for (const Platform& p : t.platforms) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
    Vector3(out, "center", p.center);
    Vector3(out, "size", p.size);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "schedule" << YAML::Value << YAML::BeginSeq;
  for (const ContactPhase& ph : t.phases) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << ph.name;
    Strings(out, "feet", ph.stance_feet);
    out << YAML::Key << "knots" << YAML::Value << ph.knots;
    Range(out, "duration", ph.min_duration, ph.max_duration);
    out << YAML::Key << "initial" << YAML::Value << Exact(ph.initial_duration);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  Range(out, "total_time", t.min_total_time, t.max_total_time);
  out << YAML::Key << "friction" << YAML::Value << Exact(t.friction);
  Range(out, "normal_force", t.min_normal_force, t.max_normal_force);
  out << YAML::Key << "clearance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "body" << YAML::Value << Exact(t.min_body_clearance);
  out << YAML::Key << "foot" << YAML::Value << Exact(t.min_foot_clearance);
  out << YAML::EndMap;
  out << YAML::Key << "foot_workspaces" << YAML::Value << YAML::BeginSeq;
  for (const FootWorkspace& w : t.foot_workspaces) {
    out << YAML::BeginMap << YAML::Key << "foot" << YAML::Value << w.foot;
    Vector3(out, "center", w.center);
    out << YAML::Key << "radius" << YAML::Value << Exact(w.radius);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "weights" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "angular_velocity" << YAML::Value << Exact(t.srb_weights.angular_velocity);
  out << YAML::Key << "force" << YAML::Value << Exact(t.srb_weights.force);
  out << YAML::Key << "rotation" << YAML::Value << Exact(t.srb_weights.rotation);
  out << YAML::Key << "touchdown_velocity" << YAML::Value
      << Exact(t.srb_weights.touchdown_velocity);
  out << YAML::EndMap;
  out << YAML::Key << "taylor_exponential" << YAML::Value << t.taylor_exponential;
  const FullBodySettings& fb = t.full_body;
  out << YAML::Key << "full_body" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "pre_landing_knots" << YAML::Value << fb.pre_landing_knots;
  out << YAML::Key << "final_joint_angles" << YAML::Value;
  Numbers(out, fb.final_joint_angles.data(), static_cast<int>(fb.final_joint_angles.size()));
  out << YAML::Key << "weights" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "configuration" << YAML::Value << Exact(fb.weight_configuration);
  out << YAML::Key << "torque" << YAML::Value << Exact(fb.weight_torque);
  out << YAML::Key << "terminal" << YAML::Value << Exact(fb.weight_terminal);
  out << YAML::EndMap;
  out << YAML::Key << "min_normal_force" << YAML::Value << Exact(fb.min_normal_force);
  out << YAML::Key << "joint_friction" << YAML::Value << fb.joint_friction;
  out << YAML::Key << "dt" << YAML::Value << Exact(fb.dt);
  out << YAML::Key << "phase_dt" << YAML::Value << YAML::BeginMap;
  for (const auto& [phase, dt] : fb.phase_dt) out << YAML::Key << phase << YAML::Value << Exact(dt);
  out << YAML::EndMap;
  out << YAML::Key << "momentum_transcription" << YAML::Value << fb.momentum_transcription;
  out << YAML::Key << "rolling_contact" << YAML::Value << fb.rolling_contact;
  out << YAML::Key << "effort_fraction" << YAML::Value << Exact(fb.effort_fraction);
  out << YAML::Key << "speed_fraction" << YAML::Value << Exact(fb.speed_fraction);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace caper::opt
