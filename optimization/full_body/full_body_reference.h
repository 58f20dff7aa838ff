#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/srb_timing/srb_plan.h"

namespace caper::opt {

/// What the full-body optimization reads from the SRB timing solution (or from a hand-made
/// reference in tests): the phase durations T_i and stance feet, the body reference sampled in time
/// (whole-body COM p and trunk rotation R, body to world), where each foot touches the terrain at
/// the start and, optionally, the SRB foot forces. FromSrbPlan fills it from the SRB timing
/// solution.
struct FullBodyReference {
  std::vector<std::string> feet;          // names, e.g. FR, FL, RR, RL
  std::vector<double> durations;          // T_i (s)
  std::vector<std::vector<int>> stance;   // per phase: indices into feet
  std::vector<double> times;              // increasing, from 0 to Σ T_i
  Eigen::Matrix3Xd com;                   // 3 × samples (world, m)
  std::vector<Eigen::Matrix3d> rotation;  // per sample
  Eigen::Matrix3Xd contact_points;        // 3 × feet: contact points at t = 0 (world)
  /// Optional (empty: none, e.g. a hand-made reference): per sample, the foot forces (3 × feet,
  /// world, N; zero in swing), held from one sample to the next as in SrbPlan. The full-body
  /// initial guess (FullBodyInitialGuess::kLegInverseKinematics) starts the stance forces from
  /// them; without them it shares the weight among the stance feet.
  std::vector<Eigen::Matrix3Xd> forces;

  /// The reference of an SRB plan: its durations, stance feet (by name), 100 Hz COM and R, and
  /// the first sample's foot positions lowered by `foot_radius` (the plan holds the foot sphere's
  /// centre; this holds the point on the surface), and its foot forces. Throws
  /// std::invalid_argument if the plan failed, has fewer than 2 samples, or names a stance foot
  /// that is not among its feet.
  static FullBodyReference FromSrbPlan(const SrbPlan& plan, double foot_radius);

  double total_time() const;
  /// p(t) linearly and R(t) along the geodesic between the samples around t (clamped to the
  /// sampled interval). Throws std::logic_error when there are fewer than 2 samples.
  void Sample(double t, Eigen::Vector3d& com_out, Eigen::Matrix3d& rotation_out) const;
  bool has_forces() const { return !forces.empty(); }
  /// The foot forces held from the sample at or before t (clamped to the sampled interval), as
  /// SrbPlan::SampleAt holds them. Throws std::logic_error when there are none.
  const Eigen::Matrix3Xd& SampleForces(double t) const;
  /// Throws std::invalid_argument naming the first inconsistency (sizes, order, stance indices).
  void Validate() const;
};

}  // namespace caper::opt
