#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace caper::opt {

/// The SRB timing solution at its knots, as the transcription holds it: states at knots
/// k = 0..N, and per interval k (from t_k to t_{k+1}) the forces, held constant, of the feet in
/// contact in that interval's phase. R maps body to world; Ω is in body axes.
struct SrbKnotTrajectory {
  std::vector<std::string> feet;
  std::vector<double> times;              // N + 1 knot times (s), times[0] = 0
  std::vector<int> interval_phase;        // N: the phase index of interval k
  Eigen::Matrix3Xd position;              // 3 x (N+1), COM, world (m)
  Eigen::Matrix3Xd velocity;              // 3 x (N+1), world (m/s)
  Eigen::Matrix3Xd angular_velocity;      // 3 x (N+1), body (rad/s)
  std::vector<Eigen::Matrix3d> rotation;  // N + 1
  /// Per knot, 3 x n_feet: a stance foot's fixed position, or for a swing foot the centre of its
  /// workspace sphere p + R c̄ (lifted to the terrain + foot radius if it would be below).
  std::vector<Eigen::Matrix3Xd> foot_positions;
  /// Per interval, 3 x n_feet, N; zero for a foot not in contact.
  std::vector<Eigen::Matrix3Xd> forces;
  /// Per interval, 3 x n_feet: where the forces act (the stance foot positions; zero for swing).
  std::vector<Eigen::Matrix3Xd> contact_positions;

  int num_intervals() const { return static_cast<int>(interval_phase.size()); }
};

}  // namespace caper::opt
