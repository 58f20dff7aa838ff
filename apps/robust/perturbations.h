#pragma once

// What a robustness trial perturbs, and how much: the ranges each trial draws from, each one on
// or off. The defaults are `caper robust`'s (DESIGN.md, "The user's surface").

#include <string>

#include <nlohmann/json.hpp>

namespace caper::robust {

/// A closed interval [lo, hi] to draw uniformly from.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

struct PerturbationRanges {
  /// Ground friction μ at takeoff and at landing, drawn separately (the landing world,
  /// MultibodyPlantConfig::landing_world, switches in while the robot is in the air).
  bool friction = true;
  Range takeoff_friction{0.4, 1.0};
  Range landing_friction{0.4, 1.0};
  /// A payload on the trunk (the model's root body): a point mass of this fraction of the robot's
  /// mass, at the trunk's COM moved by up to `payload_offset_m` in x and in y (body frame).
  bool payload = true;
  Range payload_mass_fraction{0.0, 0.15};
  double payload_offset_m = 0.03;
  /// Motor strength: each joint's torque scaled by a factor drawn from this range.
  bool motor_strength = true;
  Range torque_scale{0.9, 1.1};
  /// Actuation latency: the torque command delayed by a whole number of joint PD periods drawn
  /// uniformly from [lo, hi] (s).
  bool latency = true;
  Range latency_s{0.0, 0.002};
  /// Sensing noise in what the controllers read (StateEstimateNoise), drawn every period_s.
  bool sensing = true;
  double joint_position_sigma = 0.005;        ///< rad
  double joint_velocity_sigma = 0.1;          ///< rad/s
  double base_position_sigma = 0.01;          ///< m
  double base_rotation_sigma_deg = 1.0;       ///< deg
  double base_linear_velocity_sigma = 0.05;   ///< m/s
  double base_angular_velocity_sigma = 0.05;  ///< rad/s
  double sensing_period_s = 1e-3;
  /// The landing surface this much higher (or lower) than planned (m).
  bool landing_height = true;
  Range landing_height_m{-0.02, 0.02};
  /// The initial pose off the plan's: the whole robot moved by up to `initial_position_m` in x
  /// and in y and turned by up to `initial_heading_deg` about the vertical (a displacement that
  /// keeps the feet on the ground; a tilt or height offset would start it in the ground or in the
  /// air).
  bool initial_pose = true;
  double initial_position_m = 0.01;
  double initial_heading_deg = 2.0;
};

/// The ranges of a perturbation file (YAML; every key optional, a missing one keeps its default):
///   friction: {takeoff: [0.4, 1.0], landing: [0.4, 1.0]}   # or `false` to switch it off
///   payload: {mass_fraction: [0, 0.15], offset_m: 0.03}
///   motor_strength: {torque_scale: [0.9, 1.1]}
///   latency: {seconds: [0, 0.002]}
///   sensing: {joint_position: 0.005, joint_velocity: 0.1, base_position: 0.01,
///             base_rotation_deg: 1.0, base_linear_velocity: 0.05, base_angular_velocity: 0.05,
///             period_s: 0.001}
///   landing_height: {meters: [-0.02, 0.02]}
///   initial_pose: {position_m: 0.01, heading_deg: 2.0}
/// Each top-level key may also be `true` (the defaults) or `false` (off).
/// Throws std::invalid_argument "<file>:<line>: <key>: <what>" for a file that cannot be read, a
/// syntax error, an unknown or duplicate key, a value of the wrong kind, a range with lo > hi, a
/// negative sigma, friction <= 0, a mass fraction < 0, a torque scale <= 0, a latency < 0.
PerturbationRanges LoadPerturbations(const std::string& path);
PerturbationRanges ParsePerturbations(const std::string& yaml, const std::string& source);

/// The ranges as robust.json reports them (each perturbation: on/off and its ranges).
nlohmann::ordered_json PerturbationsToJson(const PerturbationRanges& ranges);

}  // namespace caper::robust
