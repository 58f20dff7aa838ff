#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/srb_timing/srb_knot_trajectory.h"
#include "optimization/srb_timing/srb_solve_report.h"

namespace caper::opt {

/// The SRB state and inputs at one instant of a plan.
struct SrbSample {
  double time = 0.0;
  int phase = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3Xd foot_positions;  // 3 x n_feet
  Eigen::Matrix3Xd forces;          // 3 x n_feet
};

/// What the SRB timing optimization (problem (2)) produces: the optimal phase durations and the
/// body reference resampled at a fixed rate (100 Hz by default), for the full-body optimization.
///
/// Samples are at t = j / rate for j = 0, 1, ... while t < T, plus one at T = Σ T_i exactly.
/// Between knots the samples follow the transcription: position and velocity along the exact
/// constant-force parabola, R along the geodesic R_k Exp(σ log(R_kᵀR_{k+1})), Ω linearly, forces
/// held (the interval's), foot positions linearly. The knot solution itself is kept in `knots`.
struct SrbPlan {
  std::string task_name;
  std::vector<std::string> feet;
  std::vector<std::string> phase_names;
  std::vector<double> durations;                      // T_i (s)
  std::vector<double> phase_start_times;              // Σ_{j<i} T_j (s)
  std::vector<std::vector<std::string>> stance_feet;  // per phase

  double sample_rate_hz = 100.0;
  std::vector<double> times;
  Eigen::Matrix3Xd position;                     // 3 x samples, COM, world (m)
  Eigen::Matrix3Xd velocity;                     // 3 x samples (m/s)
  std::vector<Eigen::Matrix3d> rotation;         // body to world
  Eigen::Matrix3Xd angular_velocity;             // 3 x samples, body (rad/s)
  std::vector<Eigen::Matrix3Xd> foot_positions;  // per sample, 3 x n_feet (world, m)
  std::vector<Eigen::Matrix3Xd> forces;          // per sample, 3 x n_feet (N); zero in swing

  SrbKnotTrajectory knots;
  SrbSolveReport report;

  bool ok() const { return report.success; }
  double total_time() const;
  int num_samples() const { return static_cast<int>(times.size()); }
  /// The phase containing t (the later one at a boundary; the last one at t >= T).
  int PhaseAt(double t) const;
  /// Whether `foot` (index into feet) is in contact during phase `phase`.
  bool InContact(int phase, int foot) const;
  /// The state at time t (clamped to [0, T]), interpolated between the samples: linearly for
  /// position, velocity, Ω and feet, along the geodesic for R; forces held from the sample at or
  /// before t. Throws std::logic_error if the plan has no samples.
  SrbSample SampleAt(double t) const;

  /// Resamples a knot solution. `mass` and `gravity` give the parabola between knots.
  /// Throws std::invalid_argument if the knots are empty or sample_rate_hz is not positive.
  static void Resample(const SrbKnotTrajectory& knots, double mass, const Eigen::Vector3d& gravity,
                       double sample_rate_hz, SrbPlan& plan);
};

}  // namespace caper::opt
