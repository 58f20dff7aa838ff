#include "test/report/synthetic_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace caper::report::testing {
namespace fs = std::filesystem;

namespace {

const char* const kFeet[] = {"FR", "FL", "RR", "RL"};
const char* const kParts[] = {"hip", "thigh", "calf"};

double Smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

}  // namespace

nlohmann::json SyntheticSummary(const SyntheticRunOptions& options) {
  nlohmann::json joints = nlohmann::json::array();
  for (const char* f : kFeet) {
    for (const char* p : kParts) joints.push_back(std::string(f) + "_" + p);
  }
  nlohmann::json s = {
      {"task", "synthetic_hop"},
      {"description", "A synthetic forward hop for the report tests <not a simulation>"},
      {"feet", {"FR", "FL", "RR", "RL"}},
      {"joints", joints},
      {"limits", {{"torque_nm", 33.5}, {"joint_speed_rad_s", 21.0}}},
      {"target", {{"position", {0.2, 0.0, 0.27}}, {"rotation_vector", {0.0, 0.0, 0.0}}}},
      {"start", {{"position", {0.0, 0.0, 0.27}}, {"rotation_vector", {0.0, 0.0, 0.0}}}},
      {"terrain",
       {{"platforms",
         {{{"name", "step"}, {"center", {0.45, 0.0, 0.03}}, {"size", {0.2, 0.6, 0.06}}}}}}},
      {"srb", {{"status", "ok"}, {"timings_s", {0.3, 0.1, 0.25}}, {"solve_time_s", 0.41}}},
      {"full_body",
       {{"status", "ok"},
        {"solve_time_s", 12.5},
        {"iterations", 87},
        {"max_torque_nm", options.peak_torque_nm},
        {"max_joint_speed_rad_s", 14.2}}},
      {"simulation",
       {{"success", options.success},
        {"touchdown_time_s", 0.65},
        {"final_position_error_m", 0.021},
        {"final_yaw_error_deg", 0.8},
        {"max_tilt_after_landing_deg", 3.1},
        {"body_contact", !options.success},
        {"realtime_factor", 2.4},
        {"failure", options.success ? "" : "the trunk hit the ground at t = 0.71 s"}}}};
  // A run that wrote no simulation logs did not simulate: its summary has no simulation.
  if (!options.write_logs) s.erase("simulation");
  return s;
}

void WriteSyntheticRun(const std::string& dir, const SyntheticRunOptions& options) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(fs::path(dir) / "summary.json") << SyntheticSummary(options).dump(2);
  if (!options.write_logs && !options.write_plan) return;

  std::vector<std::string> joints;
  for (const char* f : kFeet) {
    for (const char* p : kParts) joints.push_back(std::string(f) + "_" + p);
  }
  // Streams not asked for write to a null buffer (a failed-state ofstream discards output).
  auto open = [&](const char* name, bool wanted) {
    return wanted ? std::ofstream(fs::path(dir) / name) : std::ofstream();
  };
  std::ofstream state = open("state.csv", options.write_logs);
  std::ofstream reference = open("reference.csv", options.write_logs);
  std::ofstream torque = open("torque.csv", options.write_logs);
  std::ofstream forces = open("contact_forces.csv", options.write_logs);
  std::ofstream mode = open("mode.csv", options.write_logs);
  std::ofstream plan = open("joint_plan.csv", options.write_plan);
  plan << "time,x,y,z,qx,qy,qz,qw";
  for (const auto& j : joints) plan << "," << j;
  plan << ",vx,vy,vz,wx,wy,wz";
  for (const auto& j : joints) plan << "," << j << "_v";
  for (const auto& j : joints) plan << "," << j << "_tau";
  plan << "\n";
  state << "time,x,y,z,qx,qy,qz,qw";
  for (const auto& j : joints) state << "," << j;
  state << ",vx,vy,vz,wx,wy,wz";
  for (const auto& j : joints) state << "," << j << "_v";
  state << "\n";
  reference << "time";
  for (const char* suffix : {"_q_des", "_v_des", "_tau_des"}) {
    for (const auto& j : joints) reference << "," << j << suffix;
  }
  reference << ",com_x_ref,com_y_ref,com_z_ref,qx_ref,qy_ref,qz_ref,qw_ref\n";
  torque << "time";
  for (const auto& j : joints) torque << "," << j;
  torque << "\n";
  forces << "time";
  for (const char* f : kFeet) forces << "," << f << "_fx," << f << "_fy," << f << "_fz";
  forces << "\n";
  mode << "time,mode,FR,FL,RR,RL\n";

  const double takeoff = 0.35, touchdown = 0.65;
  const int n = static_cast<int>(std::lround(options.duration_s * 1000)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-3;
    const bool flight = t > takeoff && t < touchdown;
    // Base: crouch, hop 0.2 m forward along a parabola, land; pitch swings by 0.2 rad in flight.
    const double s = Smooth((t - takeoff) / (touchdown - takeoff));
    const double x = 0.2 * s;
    const double crouch = 0.06 * std::sin(std::numbers::pi * std::clamp(t / takeoff, 0.0, 1.0));
    const double z =
        flight ? 0.27 + 0.12 * std::sin(std::numbers::pi * (t - takeoff) / (touchdown - takeoff))
               : 0.27 - crouch;
    const double pitch =
        flight ? -0.2 * std::sin(2 * std::numbers::pi * (t - takeoff) / (touchdown - takeoff))
               : 0.0;
    const double qy = std::sin(pitch / 2), qw = std::cos(pitch / 2);
    std::vector<double> q, v, tau;
    for (int leg = 0; leg < 4; ++leg) {
      const double phase = 2 * std::numbers::pi * t + leg;
      const double thigh = 0.9 + 0.35 * (crouch / 0.06) + (flight ? 0.2 * std::sin(phase) : 0);
      const double calf = -1.8 - 0.5 * (crouch / 0.06);
      q.insert(q.end(), {0.02 * std::sin(phase), thigh, calf});
      v.insert(v.end(), {0.12 * std::cos(phase), flight ? 1.2 * std::cos(phase) : 0.5,
                         flight ? -3.0 : -1.0});
      const double load = flight ? 0.1 : 1.0;
      const double spike = std::exp(-std::pow((t - takeoff + 0.03) / 0.01, 2));
      tau.insert(tau.end(), {1.0 * load, -6.0 * load - 4.0 * spike,
                             load * 10.0 + (options.peak_torque_nm - 10.0) * spike});
    }
    state << t << "," << x << ",0," << z << ",0," << qy << ",0," << qw;
    for (double value : q) state << "," << value;
    state << ",0.5,0,0.1,0," << (flight ? -1.0 : 0.0) << ",0";
    for (double value : v) state << "," << value;
    state << "\n";
    reference << t;
    for (double value : q) reference << "," << value + 0.01;
    for (double value : v) reference << "," << value;
    for (double value : tau) reference << "," << value * 0.95;
    reference << "," << x << ",0," << z + 0.005 << ",0," << qy << ",0," << qw << "\n";
    torque << t;
    for (double value : tau) torque << "," << value;
    torque << "\n";
    forces << t;
    for (int leg = 0; leg < 4; ++leg) {
      const double fz =
          flight ? 0.0 : 30.5 + 40 * std::exp(-std::pow((t - takeoff + 0.03) / 0.03, 2));
      forces << "," << (flight ? 0.0 : 2.0) << "," << (leg % 2 ? 0.5 : -0.5) << "," << fz;
    }
    forces << "\n";
    if (k % 10 == 0) {
      plan << t << "," << x << ",0," << z << ",0," << qy << ",0," << qw;
      for (double value : q) plan << "," << value;
      plan << ",0.5,0,0.1,0," << (flight ? -1.0 : 0.0) << ",0";
      for (double value : v) plan << "," << value;
      for (double value : tau) plan << "," << value;
      plan << "\n";
    }
    const int c = flight ? 0 : 1;
    mode << t << "," << (t >= touchdown ? 1 : 0) << "," << c << "," << c << "," << c << "," << c
         << "\n";
  }
}

std::string FreshTestDir(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "caper_report_tests" /
                       (std::string(info->test_suite_name()) + "." + info->name() + suffix);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace caper::report::testing
