#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/model.h"
#include "report/run_data.h"

namespace caper::report {

/// One collision shape of the robot, as the replay draws it.
struct ReplayShape {
  std::string name;  ///< URDF link (and collision name, if any)
  std::string role;  ///< trunk, hip, thigh, calf, knee, foot or other: picks the colour
  bool box = true;
  Eigen::Vector3d size{0, 0, 0};  ///< box edge lengths (m)
  double radius = 0;              ///< sphere radius (m)
};

/// The robot's collision shapes placed in the world at uniformly spaced instants of state.csv,
/// from the model's forward kinematics, plus what the replay shows beside them at those instants.
struct ReplayFrames {
  std::string source = "simulation";  ///< "simulation" (state.csv) or "plan" (joint_plan.csv)
  std::vector<ReplayShape> shapes;
  std::vector<double> times;   ///< s, uniform
  std::vector<double> poses;   ///< per frame, per shape: x, y, z, qx, qy, qz, qw (world)
  std::vector<int> feet;       ///< per foot of the run: index of its shape, or -1
  std::vector<double> forces;  ///< per frame: fx, fy, fz of each foot (N), if logged
  std::vector<double> mode;    ///< per frame: 0 jumping, 1 landing, if logged
  std::vector<Eigen::Vector3d> base_path;  ///< base position per frame
  std::vector<Eigen::Vector3d> ref_path;   ///< SRB reference position per frame, if logged

  int num_frames() const { return static_cast<int>(times.size()); }
  /// A camera azimuth (deg about world z, from +x; -90 looks from -y) that sees the base's
  /// horizontal travel side-on, turned 20 deg towards the front; -70 when it travels < 5 cm.
  double SideOnAzimuthDeg() const;
  /// The world position of shape `shape` at frame `frame`.
  Eigen::Vector3d Position(int frame, int shape) const;
  /// The world orientation (body to world) of shape `shape` at frame `frame`.
  Eigen::Matrix3d Rotation(int frame, int shape) const;
};

/// The frames of `run` at `rate_hz`, from state.csv (or, without one, joint_plan.csv) (the last
/// logged instant is always a frame). Joint names of the run map to model joints `<name>_joint` or
/// `<name>`; the model must have a floating base. Throws ReportInputError if run has neither log or
/// a joint of the run is not in the model, and std::invalid_argument if rate_hz <= 0.
ReplayFrames ComputeReplayFrames(const multibody::Model& model, const RunData& run, double rate_hz);

/// Index of the last row of `time` (ascending) at or before t; 0 if t precedes it.
int RowAtOrBefore(const std::vector<double>& time, double t);

}  // namespace caper::report
