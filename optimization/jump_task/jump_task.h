#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace caper::opt {

/// An axis-aligned box the robot stands on or jumps off (world frame, m).
struct Platform {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents along x, y, z
  double top() const { return center.z() + 0.5 * size.z(); }
};

/// One phase of the contact schedule: which feet are on the ground, with N_i knots and a duration
/// T_i that the SRB timing optimization chooses in [min_duration, max_duration] (eq. 2g).
struct ContactPhase {
  std::string name;                      // e.g. "four_legs", "rear_legs", "flight"
  std::vector<std::string> stance_feet;  // names from JumpTask::feet; empty for flight
  int knots = 0;                         // N_i >= 1
  double min_duration = 0.0;             // T_i,min > 0 (s)
  double max_duration = 0.0;             // T_i,max >= T_i,min (s)
  double initial_duration = 0.0;         // the solver's initial guess, in [min, max] (s)
};

/// The weights of the SRB cost (2): ε_Ω Ωᵀ Ω + ε_f fᵀ f + ε_R e_Rᵀ e_R per knot (ε_R, ε_Ω >> ε_f).
/// ε_Ω is 0.01, not 1: the angular-velocity term falls as the flight lengthens, and at 1 it
/// outweighed the force term so far that every flip's phases went to their upper bounds. At 0.01
/// the effort term, the one the timings are meant to minimize (§II-B), weighs in and the flips'
/// flights come out inside their bounds (benchmarks/RESULTS.md, "SRB timing").
struct SrbWeights {
  double angular_velocity = 0.01;  // ε_Ω
  double force = 1e-4;             // ε_f
  double rotation = 10.0;          // ε_R
  /// ε_v |v_xy(T)|²: the COM's horizontal speed at touchdown (not in eq. (2)). A landing absorbs
  /// vertical speed in the legs' stroke, but horizontal speed only through friction under feet
  /// that must not trip: left free, a sideways jump down lands at 1.5 m/s and tips over.
  double touchdown_velocity = 0.0;  // ε_v
};

/// The kinematic box of eq. (2c) for one foot: in the body frame, relative to the COM, the foot
/// stays within `radius` of `center`.
struct FootWorkspace {
  std::string foot;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// What the full-body optimization (§II-C) reads from a task; defaults are filled by the loader.
struct FullBodySettings {
  int pre_landing_knots = 0;               // a in §II-C: knots before the end at q_N^d, q̇ = 0
  std::vector<double> final_joint_angles;  // q_N^d (12 for the A1), empty = the robot's stance
  double weight_configuration = 1.0;       // ε_q
  double weight_torque = 1e-3;             // ε_τ
  double weight_terminal = 10.0;           // ε_N
  double min_normal_force = 5.0;           // F_min (N)
  /// Knot step of problem (5) (s): the paper's 10 ms; a fast flip may need less.
  double dt = 0.01;
  /// Knot steps of single phases (schedule phase name, s) in place of dt there: a flip needs
  /// fine knots only where its last push turns it. Every step in use is an integer multiple of
  /// the smallest, the plan's output step (JointPlan::dt).
  std::vector<std::pair<std::string, double>> phase_dt;
  /// The base on SO(3) × R³ and the base rows of (4) as the centroidal momentum balance
  /// (FullBodyOptions::world_frame_step and kMomentumBalance): plans whose flights keep their
  /// momentum and whose stance momentum follows the planned forces (opt::CheckPlanPhysics).
  /// false: the base rows as the RNEA's at knot k, whose flights drift by 6-36 % of their angular
  /// momentum at 10 ms knots, though four jumps land more often with it (benchmarks/RESULTS.md,
  /// "Robustness", plan physics).
  bool momentum_transcription = true;
  /// The plant's foot contact (FullBodyOptions::contact_below_foot and rolling_feet): each stance
  /// force at the foot sphere's lowest point, the sphere rolling without slipping. false: at the
  /// sphere's centre, held where it touched down, which six jumps land more often on
  /// (benchmarks/RESULTS.md, "Robustness", the contact point).
  bool rolling_contact = true;
  /// Plan within this fraction of each joint's effort and speed limit (the URDF's), so that the
  /// feedback keeps the rest to correct with: a plan on its limits leaves the controllers none.
  double effort_fraction = 1.0;
  double speed_fraction = 1.0;
  // The joints' viscous and Coulomb friction (the URDF's) in (4), as the plant has them, so that
  // the planned torques are those the plant needs: the barrel roll lands nearer its target
  // (benchmarks/RESULTS.md, "The pipeline in closed loop").
  bool joint_friction = true;
};

/// A jump as data: where the robot starts and lands, the terrain, the contact schedule and the
/// optimization's settings. Loaded from YAML by LoadJumpTask; the paper's jumps ship as files in
/// data/tasks/. Positions are of the whole-body COM in the world frame (m); rotations are
/// rotation vectors (axis × angle, rad) applied in the body frame, R_target = R_start·Exp(φ), and
/// *unwrapped*: a double barrel roll is φ = (4π, 0, 0), not the identity.
struct JumpTask {
  std::string name;
  std::string description;
  std::string source;  // the file it was read from ("" when built in code)

  std::string robot = "a1";
  std::vector<std::string> feet = {"FR", "FL", "RR", "RL"};

  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_rotation_vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_rotation_vector = Eigen::Vector3d::Zero();

  std::vector<Platform> platforms;  // besides the ground plane z = 0
  std::vector<ContactPhase> phases;
  double min_total_time = 0.0;  // T_min of (2g) (s)
  double max_total_time = 0.0;  // T_max of (2g) (s)

  double friction = 0.6;          // μ
  double min_normal_force = 5.0;  // on a stance foot (N)
  double max_normal_force = 250.0;
  double min_body_clearance = 0.1;  // COM height above the terrain below it, at every knot (m)
  double min_foot_clearance = 0.0;  // swing-foot height above the terrain (m)

  std::vector<FootWorkspace> foot_workspaces;  // (2c); empty = the robot's defaults
  SrbWeights srb_weights;
  bool taylor_exponential = false;  // advance R by eq. (3) instead of the exact exponential
  FullBodySettings full_body;

  int total_knots() const {
    int n = 0;
    for (const ContactPhase& p : phases) n += p.knots;
    return n;
  }
};

}  // namespace caper::opt
