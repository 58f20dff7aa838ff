#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "report/run_data.h"

namespace caper::report {

/// One curve of a plot: the series named `key` of the PlotSet.
struct PlotLine {
  std::string key;
  std::string label;
  std::string color;           ///< "#rrggbb"
  std::string dash = "solid";  ///< solid, dashed or dotted
  bool step = false;           ///< drawn as a staircase (modes, contact flags)
};

/// A horizontal line at a limit (e.g. +-33.5 N·m).
struct PlotLimit {
  double value = 0;
  std::string label;
};

struct Plot {
  std::string id;     ///< unique, e.g. torque_FR
  std::string group;  ///< plots sharing a group form one PNG, plots/<group>.png
  std::string title;
  std::string ylabel;
  std::vector<PlotLine> lines;
  std::vector<PlotLimit> limits;
  bool fixed_y = false;  ///< y axis from y_min to y_max instead of fitted to the data
  double y_min = 0, y_max = 0;
};

/// The time series of a run on one common time grid (state.csv's instants, thinned to at most
/// kMaxSamples), and the plots drawn from them: the same specs drive the HTML page and the PNGs.
/// Series that are missing at a grid instant (a log that starts later) are NaN.
struct PlotSet {
  static constexpr int kMaxSamples = 2000;
  std::vector<double> time;
  std::map<std::string, std::vector<double>> series;
  std::vector<Plot> plots;

  bool empty() const { return time.empty(); }
  /// Groups in the order of their first plot.
  std::vector<std::string> Groups() const;
};

/// Base position vs the SRB reference; orientation (roll, pitch, yaw, unwrapped so a flip reads
/// 0 -> 360 deg) vs reference; joint angles vs q_des per leg (the tracking of the paper's Fig. 7);
/// torques with +-limit (Fig. 5b, 5c) and the planned tau_des; joint speeds with +-limit; normal
/// and tangential contact forces; controller mode and contact flags. Torques and forces are thinned
/// by keeping each bucket's largest magnitude, so a peak is never dropped. Plots whose logs are
/// missing are left out; an empty set if no log is there.
PlotSet BuildPlotSet(const RunData& run);

/// ZYX Euler angles (roll, pitch, yaw; rad) of body-to-world quaternions, continuous in time: at
/// each sample the one of the two equivalent triples nearest the previous one, unwrapped by 2 pi.
std::vector<std::array<double, 3>> ContinuousEuler(const std::vector<double>& qx,
                                                   const std::vector<double>& qy,
                                                   const std::vector<double>& qz,
                                                   const std::vector<double>& qw);

/// Peaks over the whole logs at their full rate (not the thinned grid).
struct RunPeaks {
  bool has_torque = false, has_speed = false, has_tracking = false;
  double torque = 0, torque_time = 0;  ///< max |tau| (N·m) and when
  std::string torque_joint;
  double speed = 0, speed_time = 0;  ///< max |qdot| (rad/s) and when
  std::string speed_joint;
  double tracking = 0, tracking_time = 0;  ///< max |q - q_des| (rad) while mode = 0 (jumping)
  std::string tracking_joint;
};
RunPeaks ComputePeaks(const RunData& run);

}  // namespace caper::report
