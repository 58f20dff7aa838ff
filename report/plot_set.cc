#include "report/plot_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "report/replay_frames.h"

namespace caper::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;
const char* const kXyzColors[] = {"#d62728", "#2ca02c", "#1f77b4"};
const char* const kJointColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c"};
const char* const kFootColors[] = {"#d62728", "#1f77b4", "#ff7f0e",
                                   "#2ca02c", "#9467bd", "#8c564b"};

enum class Thin { kSample, kPeak, kStep };

// Values of `column` (with its table's `time`) at the grid: per grid bucket [g_k, g_k+1) the first
// sample (kSample, kStep) or the largest in magnitude (kPeak); with no sample in the bucket,
// interpolated (kSample, kPeak) or held (kStep) inside the log's time span, NaN outside.
std::vector<double> Resample(const std::vector<double>& time, const std::vector<double>& column,
                             const std::vector<double>& grid, Thin thin) {
  std::vector<double> out(grid.size(), kNaN);
  if (time.empty()) return out;
  std::size_t i = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double begin = grid[k];
    const double end = k + 1 < grid.size() ? grid[k + 1] : std::numeric_limits<double>::infinity();
    while (i < time.size() && time[i] < begin) ++i;
    std::size_t j = i;
    double best = kNaN;
    for (; j < time.size() && time[j] < end; ++j) {
      if (std::isnan(best) || (thin == Thin::kPeak && std::abs(column[j]) > std::abs(best))) {
        best = column[j];
      }
      if (thin != Thin::kPeak) break;
    }
    if (!std::isnan(best) || j > i) {
      out[k] = best;
    } else if (begin >= time.front() && begin <= time.back() && i > 0 && i < time.size()) {
      const double s = (begin - time[i - 1]) / (time[i] - time[i - 1]);
      out[k] =
          thin == Thin::kStep ? column[i - 1] : column[i - 1] + s * (column[i] - column[i - 1]);
    }
  }
  return out;
}

std::string Leg(const std::string& joint) { return joint.substr(0, joint.find('_')); }
std::string Part(const std::string& joint) {
  const std::size_t u = joint.find('_');
  return u == std::string::npos ? joint : joint.substr(u + 1);
}

// The run's legs in order, each with the indices of its joints.
std::vector<std::pair<std::string, std::vector<int>>> Legs(const std::vector<std::string>& joints) {
  std::vector<std::pair<std::string, std::vector<int>>> legs;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const std::string leg = Leg(joints[j]);
    auto it = std::find_if(legs.begin(), legs.end(), [&](const auto& l) { return l.first == leg; });
    if (it == legs.end()) {
      legs.push_back({leg, {}});
      it = legs.end() - 1;
    }
    it->second.push_back(static_cast<int>(j));
  }
  return legs;
}

}  // namespace

std::vector<std::string> PlotSet::Groups() const {
  std::vector<std::string> groups;
  for (const Plot& p : plots) {
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  }
  return groups;
}

std::vector<std::array<double, 3>> ContinuousEuler(const std::vector<double>& qx,
                                                   const std::vector<double>& qy,
                                                   const std::vector<double>& qz,
                                                   const std::vector<double>& qw) {
  std::vector<std::array<double, 3>> out;
  std::array<double, 3> previous{};
  bool have_previous = false;
  for (std::size_t k = 0; k < qx.size(); ++k) {
    const double n = std::sqrt(qx[k] * qx[k] + qy[k] * qy[k] + qz[k] * qz[k] + qw[k] * qw[k]);
    if (!(n > 1e-9) || !std::isfinite(n)) {
      out.push_back({kNaN, kNaN, kNaN});
      continue;
    }
    const double x = qx[k] / n, y = qy[k] / n, z = qz[k] / n, w = qw[k] / n;
    const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
    const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    std::array<std::array<double, 3>, 2> candidates{
        {{roll, pitch, yaw}, {roll + kPi, kPi - pitch, yaw + kPi}}};
    if (!have_previous) {
      out.push_back(candidates[0]);
      previous = candidates[0];
      have_previous = true;
      continue;
    }
    double best_distance = std::numeric_limits<double>::infinity();
    std::array<double, 3> best{};
    for (auto& c : candidates) {
      double distance = 0;
      for (int i = 0; i < 3; ++i) {
        c[i] += 2 * kPi * std::round((previous[i] - c[i]) / (2 * kPi));
        distance += std::abs(c[i] - previous[i]);
      }
      if (distance < best_distance) {
        best_distance = distance;
        best = c;
      }
    }
    out.push_back(best);
    previous = best;
  }
  return out;
}

PlotSet BuildPlotSet(const RunData& run) {
  PlotSet set;
  const CsvTable* base = run.Motion()         ? run.Motion()
                         : run.torque         ? &*run.torque
                         : run.mode           ? &*run.mode
                         : run.contact_forces ? &*run.contact_forces
                                              : nullptr;
  if (!base || base->rows() == 0) return set;
  const std::vector<double>& base_time = base->Column("time");
  const std::size_t stride = std::max<std::size_t>(
      1, (base_time.size() + PlotSet::kMaxSamples - 1) / PlotSet::kMaxSamples);
  for (std::size_t i = 0; i < base_time.size(); i += stride) set.time.push_back(base_time[i]);

  auto add = [&](const CsvTable& table, const std::string& column, const std::string& key,
                 Thin thin) {
    set.series[key] = Resample(table.Column("time"), table.Column(column), set.time, thin);
  };
  const auto legs = Legs(run.joints);

  // Without a simulation log the plan's motion is plotted, and says so in every title.
  const std::string planned = run.MotionIsPlan() ? "Planned: " : "";
  if (const CsvTable* motion = run.Motion()) {
    const CsvTable& s = *motion;
    Plot com{"com", "com", planned + "Base position vs SRB reference", "m", {}, {}};
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      add(s, axes[i], axes[i], Thin::kSample);
      com.lines.push_back({axes[i], axes[i], kXyzColors[i]});
      if (run.reference) {
        const std::string ref = std::string("com_") + axes[i] + "_ref";
        add(*run.reference, ref, ref, Thin::kSample);
        com.lines.push_back({ref, std::string(axes[i]) + " ref", kXyzColors[i], "dashed"});
      }
    }
    set.plots.push_back(com);

    Plot rpy{"orientation",
             "orientation",
             planned + "Body orientation (ZYX Euler, unwrapped) vs reference",
             "deg",
             {},
             {}};
    const char* names[] = {"roll", "pitch", "yaw"};
    auto euler_series = [&](const CsvTable& table, const std::string& suffix) {
      std::vector<std::vector<double>> q;
      for (const char* c : {"qx", "qy", "qz", "qw"}) {
        q.push_back(
            Resample(table.Column("time"), table.Column(c + suffix), set.time, Thin::kSample));
      }
      const auto euler = ContinuousEuler(q[0], q[1], q[2], q[3]);
      for (int i = 0; i < 3; ++i) {
        std::vector<double>& out = set.series[names[i] + suffix];
        for (const auto& e : euler) out.push_back(e[i] * 180.0 / kPi);
      }
    };
    euler_series(s, "");
    for (int i = 0; i < 3; ++i) rpy.lines.push_back({names[i], names[i], kXyzColors[i]});
    if (run.reference) {
      euler_series(*run.reference, "_ref");
      // A reference row with an all-zero quaternion has no SRB sample: its COM is no reference.
      const std::vector<double>& roll_ref = set.series["roll_ref"];
      for (const char* c : {"com_x_ref", "com_y_ref", "com_z_ref"}) {
        std::vector<double>& values = set.series[c];
        for (std::size_t k = 0; k < values.size(); ++k) {
          if (std::isnan(roll_ref[k])) values[k] = kNaN;
        }
      }
      for (int i = 0; i < 3; ++i) {
        rpy.lines.push_back({std::string(names[i]) + "_ref", std::string(names[i]) + " ref",
                             kXyzColors[i], "dashed"});
      }
    }
    set.plots.push_back(rpy);

    for (const auto& [leg, indices] : legs) {
      Plot joints{"joints_" + leg, "joints", planned + leg + " joint angles vs q_des",
                  "rad",           {},       {}};
      for (std::size_t n = 0; n < indices.size(); ++n) {
        const std::string& j = run.joints[indices[n]];
        const char* color = kJointColors[n % 3];
        add(s, j, j, Thin::kSample);
        joints.lines.push_back({j, Part(j), color});
        if (run.reference) {
          add(*run.reference, j + "_q_des", j + "_q_des", Thin::kSample);
          joints.lines.push_back({j + "_q_des", Part(j) + " q_des", color, "dashed"});
        }
      }
      set.plots.push_back(joints);
    }
  }
  // Applied torques (torque.csv), else the plan's (joint_plan.csv, <joint>_tau).
  const CsvTable* torques = run.torque ? &*run.torque : run.MotionIsPlan() ? run.Motion() : nullptr;
  if (torques) {
    const std::string suffix = run.torque ? "" : "_tau";
    for (const auto& [leg, indices] : legs) {
      Plot torque{
          "torque_" + leg, "torques", (run.torque ? "" : "Planned: ") + leg + " joint torques",
          "N·m",           {},        {}};
      for (std::size_t n = 0; n < indices.size(); ++n) {
        const std::string& j = run.joints[indices[n]];
        const char* color = kJointColors[n % 3];
        add(*torques, j + suffix, j + "_tau", Thin::kPeak);
        torque.lines.push_back({j + "_tau", Part(j), color});
        if (run.reference) {
          add(*run.reference, j + "_tau_des", j + "_tau_des", Thin::kPeak);
          torque.lines.push_back({j + "_tau_des", Part(j) + " tau_des", color, "dotted"});
        }
      }
      torque.limits = {{run.torque_limit, "+limit"}, {-run.torque_limit, "-limit"}};
      set.plots.push_back(torque);
    }
  }
  if (run.state) {
    for (const auto& [leg, indices] : legs) {
      Plot speed{"speed_" + leg, "speeds", leg + " joint speeds", "rad/s", {}, {}};
      for (std::size_t n = 0; n < indices.size(); ++n) {
        const std::string& j = run.joints[indices[n]];
        add(*run.state, j + "_v", j + "_v", Thin::kPeak);
        speed.lines.push_back({j + "_v", Part(j), kJointColors[n % 3]});
      }
      speed.limits = {{run.speed_limit, "+limit"}, {-run.speed_limit, "-limit"}};
      set.plots.push_back(speed);
    }
  }
  if (run.contact_forces) {
    const CsvTable& f = *run.contact_forces;
    Plot normal{"force_normal", "forces", "Contact force, vertical (world z)", "N", {}, {}};
    Plot tangential{
        "force_tangential", "forces", "Contact force, horizontal magnitude", "N", {}, {}};
    for (std::size_t i = 0; i < run.feet.size(); ++i) {
      const std::string& foot = run.feet[i];
      const char* color = kFootColors[i % 6];
      add(f, foot + "_fz", foot + "_fz", Thin::kPeak);
      normal.lines.push_back({foot + "_fz", foot, color});
      std::vector<double> horizontal(f.rows());
      const auto& fx = f.Column(foot + "_fx");
      const auto& fy = f.Column(foot + "_fy");
      for (int r = 0; r < f.rows(); ++r) horizontal[r] = std::hypot(fx[r], fy[r]);
      set.series[foot + "_fxy"] = Resample(f.Column("time"), horizontal, set.time, Thin::kPeak);
      tangential.lines.push_back({foot + "_fxy", foot, color});
    }
    set.plots.push_back(normal);
    set.plots.push_back(tangential);
  }
  if (run.mode) {
    const CsvTable& m = *run.mode;
    Plot mode{"mode",
              "mode",
              "Controller mode (0 jumping, 1 landing) and contact (foot i: 2i+2 = "
              "flight, 2i+3 = contact)",
              "",
              {},
              {}};
    add(m, "mode", "mode", Thin::kStep);
    mode.lines.push_back({"mode", "mode", "#000000", "solid", true});
    for (std::size_t i = 0; i < run.feet.size(); ++i) {
      const std::string& foot = run.feet[i];
      std::vector<double> values =
          Resample(m.Column("time"), m.Column(foot), set.time, Thin::kStep);
      for (double& v : values) v = v + 2.0 * i + 2.0;
      set.series[foot + "_contact"] = values;
      mode.lines.push_back(
          {foot + "_contact", foot + " contact", kFootColors[i % 6], "solid", true});
    }
    mode.fixed_y = true;
    mode.y_min = -0.5;
    mode.y_max = 2.0 * run.feet.size() + 2.5;
    set.plots.push_back(mode);
  }
  return set;
}

RunPeaks ComputePeaks(const RunData& run) {
  RunPeaks peaks;
  if (run.torque && run.torque->rows() > 0) {
    const auto& time = run.torque->Column("time");
    for (const std::string& j : run.joints) {
      const auto& tau = run.torque->Column(j);
      for (std::size_t r = 0; r < tau.size(); ++r) {
        if (!peaks.has_torque || std::abs(tau[r]) > peaks.torque) {
          peaks.has_torque = true;
          peaks.torque = std::abs(tau[r]);
          peaks.torque_time = time[r];
          peaks.torque_joint = j;
        }
      }
    }
  }
  if (run.state && run.state->rows() > 0) {
    const auto& time = run.state->Column("time");
    for (const std::string& j : run.joints) {
      const auto& v = run.state->Column(j + "_v");
      for (std::size_t r = 0; r < v.size(); ++r) {
        if (!peaks.has_speed || std::abs(v[r]) > peaks.speed) {
          peaks.has_speed = true;
          peaks.speed = std::abs(v[r]);
          peaks.speed_time = time[r];
          peaks.speed_joint = j;
        }
      }
    }
    if (run.reference && run.reference->rows() > 0) {
      const auto& ref_time = run.reference->Column("time");
      for (const std::string& j : run.joints) {
        const auto& q = run.state->Column(j);
        const auto& q_des = run.reference->Column(j + "_q_des");
        for (std::size_t r = 0; r < q.size(); ++r) {
          if (time[r] < ref_time.front() || time[r] > ref_time.back()) continue;
          if (run.mode && run.mode->rows() > 0) {
            const auto& mode_time = run.mode->Column("time");
            if (run.mode->Column("mode")[RowAtOrBefore(mode_time, time[r])] >= 1) continue;
          }
          const double error = std::abs(q[r] - q_des[RowAtOrBefore(ref_time, time[r])]);
          if (!peaks.has_tracking || error > peaks.tracking) {
            peaks.has_tracking = true;
            peaks.tracking = error;
            peaks.tracking_time = time[r];
            peaks.tracking_joint = j;
          }
        }
      }
    }
  }
  return peaks;
}

}  // namespace caper::report
