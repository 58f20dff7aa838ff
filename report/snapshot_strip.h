#pragma once

#include <limits>
#include <string>

#include "report/replay_frames.h"
#include "report/run_data.h"

namespace caper::report {

struct SnapshotStripOptions {
  int count = 8;  ///< instants, evenly spaced from the first frame to the last
  /// Camera direction about world z, from +x (-90: from -y); NaN: frames.SideOnAzimuthDeg().
  double azimuth_deg = std::numeric_limits<double>::quiet_NaN();
  double elevation_deg = 14.0;  ///< camera height above the horizon
  int panel_width_px = 320;
};

/// The gnuplot commands that draw the paper's Fig. 1 / Fig. 6 motion strip into `png_path`: the
/// robot's collision shapes at `count` evenly spaced frames, side by side, each panel showing the
/// same world window (so travel reads left to right in every panel) with the ground and the
/// platforms, in an orthographic view. The projection and hidden-face ordering (back faces
/// culled, painter's order by depth) are done here, so gnuplot only fills polygons and circles.
/// Throws std::invalid_argument if frames is empty or options.count < 1.
std::string SnapshotStripScript(const ReplayFrames& frames, const RunData& run,
                                const std::string& png_path, const SnapshotStripOptions& options);

}  // namespace caper::report
