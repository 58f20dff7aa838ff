#pragma once

// Does a plan obey physics? Computed from the plan's configurations and velocities with the
// multibody model, independently of the transcription that made it: in every flight the
// whole-body COM must follow a parabola under gravity alone and the centroidal angular momentum
// must stay what it was at lift-off; in stance the momentum must change as the planned contact
// forces and gravity push it. A transcription that lets these slip plans flights the plant then
// cannot follow, however well it is tracked.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/model.h"
#include "optimization/full_body/joint_plan.h"

namespace caper::opt {

struct FlightPhysics {
  int first_knot = 0;  ///< the first knot without contact force (lift-off)
  int last_knot = 0;   ///< the last one (touchdown is the knot after)
  /// The COM's least-squares parabola c(t) = c0 + v0 t + ½ a t² over the flight's inner knots
  /// (all but the first and last): its acceleration (m/s²) and the fit's RMS residual (m).
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  double com_fit_residual_m = 0.0;
  /// |a_z / g| − 1 and |a_xy| (m/s²).
  double vertical_error = 0.0;
  double horizontal_acceleration = 0.0;
  /// The centroidal angular momentum over the flight's knots: its mean (N·m·s) and the largest
  /// deviation from it, relative to max(|mean|, kAngularMomentumFloor).
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
  double angular_momentum_drift = 0.0;
};

struct PlanPhysics {
  std::vector<FlightPhysics> flights;
  /// The worst of the flights' figures (0 without a flight).
  double max_vertical_error = 0.0;
  double max_horizontal_acceleration = 0.0;
  double max_angular_momentum_drift = 0.0;
  /// Stance: the worst interval's linear momentum balance error, |m Δv_com/dt − (Σf + m g)|,
  /// relative to the robot's weight m|g| (the plan's forces at the interval's first knot).
  double max_stance_force_error = 0.0;
  /// Stance, angular: the centroidal angular momentum the knots gain beyond the planned forces'
  /// moments about the COM, Σ_k (ΔL_k − dt Σ_s (p_s − c) × F_s), accumulated from each stance's
  /// first interval (the error it carries into the flight, largest over the stance), relative to
  /// max(the plan's largest |L|, kAngularMomentumFloor). p_s is the contact point, and q_k's.
  double max_stance_angular_error = 0.0;
  /// Within the bounds below.
  bool ok = false;
};

/// The angular momentum a flight's drift is measured against when its own is smaller (N·m·s): a
/// jump that hardly turns has next to none, and a relative drift of nothing is no test.
inline constexpr double kAngularMomentumFloor = 0.1;

/// The bounds a plan must keep: 1 % of g vertically, 0.05 m/s² horizontally, 0.5 % of the
/// angular momentum, and (stance) 5 % of the weight and 1 % of the angular momentum.
struct PlanPhysicsBounds {
  double vertical_error = 0.01;
  double horizontal_acceleration = 0.05;
  double angular_momentum_drift = 0.005;
  double stance_force_error = 0.05;
  double stance_angular_error = 0.01;
};

/// Where the plan's contact forces act: the model's foot frame of each of the plan's feet (its
/// order), and how far below the frame's origin (world −z) the force acts, the foot sphere's
/// radius for a sphere on flat ground (as the plant has it).
struct PlanContactPoints {
  std::vector<std::string> foot_frames;
  double depth = 0.0;
};

/// The physics figures of `plan` (configurations, velocities and contact forces per knot) on
/// `model` (floating base, the plan's joint order) with its forces at `contacts`. A knot is in
/// flight when all its contact forces are zero; a flight needs at least 4 knots for its parabola
/// (shorter ones are skipped). Throws std::invalid_argument if the plan's sizes do not fit the
/// model or the contacts (one frame of the model per foot).
PlanPhysics CheckPlanPhysics(const multibody::Model& model, const JointPlan& plan,
                             const PlanContactPoints& contacts,
                             const PlanPhysicsBounds& bounds = {});

}  // namespace caper::opt
