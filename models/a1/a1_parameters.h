#pragma once

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace caper::a1 {

// Joint-side position range of one joint, in rad.
struct JointRange {
  double lower;
  double upper;
};

// Torque the actuator can deliver at a given joint speed, in N·m, lower <= upper.
struct TorqueRange {
  double lower;
  double upper;
};

// The A1 knee-actuator voltage model used by the paper's authors. A joint torque τ (N·m) at joint
// speed q̇ (rad/s) needs the motor voltage
//   V = τ·R/(Kt·gr) + q̇·gr·Kt
// (the first term drives the motor current τ/(Kt·gr) through the winding resistance R, the second
// is the back-EMF of the motor turning at gr·q̇). Requiring |V| <= V_max gives
//   (-V_max - gr·Kt·q̇)·Kt·gr/R  <=  τ  <=  (V_max - gr·Kt·q̇)·Kt·gr/R,
// and the gearbox limit |τ| <= max_joint_torque caps both ends. The upper end reaches 0 at the
// no-load speed q̇_0 = V_max/(gr·Kt); with gr = 8.5 and Kt = 4/34 N·m/A, gr·Kt = 1 V·s/rad, so
// q̇_0 = 21.5 rad/s. The stall torque V_max·Kt·gr/R ≈ 62 N·m exceeds 33.5, so the cap holds up to
// q̇ = q̇_0 - 33.5·R/(Kt·gr)² ≈ 9.9 rad/s.
// The numbers are those of the authors' code (gr = 8.5); the paper's Table I rounds gr to 9.
struct ActuatorModel {
  double gear_ratio = 8.5;
  double torque_constant = 4.0 / 34.0;                             // Kt at the motor, N·m/A
  double winding_resistance = 25.0 * (4.0 / 34.0) * (4.0 / 34.0);  // R = 25·Kt², Ω
  double max_voltage = 21.5;                                       // V
  double max_joint_torque = 33.5;                                  // N·m, joint side

  // q̇_0 = V_max/(gr·Kt), in rad/s: the speed at which the torque in the direction of motion is 0.
  double NoLoadSpeed() const;

  // Feasible joint torques at joint speed `joint_speed` (rad/s, any sign). When |q̇| > q̇_0 the
  // voltage band excludes τ = 0 and the range lies entirely on the braking side; beyond
  // |q̇| = q̇_0 + max_joint_torque·R/(gr·Kt)² it is empty (lower > upper): no torque is feasible.
  // Throws std::invalid_argument if a parameter is not positive or joint_speed is not finite.
  TorqueRange TorqueRangeAt(double joint_speed) const;

  // Largest |τ| in the direction of motion at speed |joint_speed|: the upper end of TorqueRangeAt
  // for q̇ >= 0 (and, by symmetry, minus the lower end for q̇ < 0), clamped to [0, max_joint_torque].
  // Equals max_joint_torque at q̇ = 0 and 0 for |q̇| >= q̇_0.
  double TorqueLimit(double joint_speed) const;
};

// Named numbers of the Unitree A1 as modelled in data/robots/a1/a1.urdf. Units SI (m, kg, rad, N,
// N·m, rad/s). Leg order everywhere: FR, FL, RR, RL; joint order within a leg: hip, thigh, calf.
struct A1Parameters {
  static constexpr int kNumLegs = 4;
  static constexpr int kJointsPerLeg = 3;
  static constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

  std::array<std::string_view, kNumLegs> leg_names{"FR", "FL", "RR", "RL"};
  std::array<std::string_view, kNumLegs> foot_frames{"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

  // Total mass of the URDF: 4.713 kg trunk + 4 legs of 1.935 kg.
  double total_mass = 12.453;

  // URDF position limits.
  JointRange hip_range{-0.802851455917, 0.802851455917};
  JointRange thigh_range{-1.0471975512, 4.18879020479};
  JointRange calf_range{-2.69653369433, -0.916297857297};
  double max_joint_torque = 33.5;  // N·m
  double max_joint_speed = 21.0;   // rad/s
  double joint_damping = 0.01;     // N·m·s/rad
  double joint_friction = 0.2;     // N·m (Coulomb)
  ActuatorModel actuator;

  double foot_radius = 0.02;  // m, collision sphere

  // Nominal poses as (hip, thigh, calf), the same for every leg.
  std::array<double, 3> standing_leg_pose{0.0, 0.9, -1.8};  // base height standing_height
  double standing_height = 0.27;
  std::array<double, 3> crouch_leg_pose{0.0, 1.2566, -2.355};  // pre-jump crouch

  // Contact.
  double friction_coefficient = 0.6;
  double contact_force_threshold = 8.0;  // N: a foot reporting more is in contact
  double min_normal_force = 5.0;         // N, for a foot in stance
  double max_normal_force = 250.0;       // N

  // Position range of joint `joint` (0 hip, 1 thigh, 2 calf). Throws std::invalid_argument
  // otherwise.
  const JointRange& JointRangeOf(int joint) const;

  // The 12 joint positions of a leg pose repeated for FR, FL, RR, RL.
  Eigen::Matrix<double, kNumJoints, 1> AllLegs(const std::array<double, 3>& leg_pose) const;

  // Joint names `<leg>_<hip|thigh|calf>_joint` in the order above.
  std::array<std::string, kNumJoints> JointNames() const;
};

// The path of the A1's URDF (data/robots/a1/a1.urdf) in caper's data folder
// (framework/common/find_resource.h). Throws caper::ResourceNotFound if it is missing.
std::string A1UrdfPath();

}  // namespace caper::a1
