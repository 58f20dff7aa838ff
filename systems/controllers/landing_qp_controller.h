#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "models/multibody/data.h"
#include "models/multibody/model.h"
#include "optimization/qp/dense_qp.h"
#include "optimization/qp/dense_qp_solution.h"
#include "optimization/qp/dense_qp_solver.h"
#include "systems/controllers/leg_kinematics.h"

namespace caper {

/// Where the landing controller brings the trunk: base origin at (x, y, height) in the world,
/// heading `yaw` (rad) about world z, level (zero roll and pitch).
struct LandingSetpoint {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double height = 0.27;  // m (the A1's standing height)
};

/// Gains, weights and limits of LandingQpController. The defaults are the A1's: mass and
/// standing composite inertia of a1::MakeA1SrbModel, μ = 0.6, normal forces 5-250 N.
struct LandingQpParameters {
  LandingQpParameters();  // the A1 defaults

  double mass;                               ///< kg (SRB)
  Eigen::Matrix3d inertia;                   ///< about the COM, body axes, kg·m² (SRB)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< world, m/s²
  double friction_coefficient = 0.6;         ///< μ of the friction pyramid
  double min_normal_force = 5.0;             ///< N, for a foot in contact
  double max_normal_force = 250.0;           ///< N
  /// How far below each foot frame's origin (world −z) the ground's force acts: the foot
  /// sphere's radius, where the plant applies it (the A1's 0.02 m). The wrench's arms and the
  /// stance torques take that point: at the frame's origin, a braking force's moment is short by
  /// r·|f_xy| a foot, nose-down in a forward landing.
  double contact_depth = 0.0;
  Eigen::Vector3d kp_position{60.0, 60.0, 120};       ///< 1/s², world axes
  Eigen::Vector3d kd_position{14.0, 14.0, 20.0};      ///< 1/s
  Eigen::Vector3d kp_orientation{250.0, 250.0, 120};  ///< 1/s², body axes (roll, pitch, yaw)
  Eigen::Vector3d kd_orientation{30.0, 30.0, 20.0};   ///< 1/s, body axes
  /// S: weights of the wrench residual [force (3); moment (3)].
  Eigen::Matrix<double, 6, 1> wrench_weights =
      (Eigen::Matrix<double, 6, 1>() << 1.0, 1.0, 1.0, 250.0, 250.0, 100.0).finished();
  double force_weight = 1e-4;  ///< α (W = I): ‖f‖² regularization, 1/N² relative to S
  double swing_kp = 40.0;      ///< N·m/rad, joint PD of the swing legs (and non-leg joints)
  double swing_kd = 1.0;       ///< N·m·s/rad
  /// Add the legs' own gravity torques G_leg(q) to the stance torques (see the class comment).
  bool leg_gravity_compensation = true;
  /// Hold the trunk where it touched down (x, y latched at the first tick with a foot in contact
  /// after at least 40 ticks with none) instead of pulling it to the setpoint's (x, y): a landing
  /// controller stops the robot; dragging a jump that fell short to its target tips it over.
  bool hold_touchdown_position = false;
  /// Scale the desired horizontal acceleration by the vertical support it leans on,
  /// p̈_des,xy ← p̈_des,xy (g + p̈_des,z)₊ / g, and cap its norm at
  /// horizontal_friction_fraction · μ (g + p̈_des,z)₊: the QP then asks for horizontal force in
  /// proportion to the normal force it asks for, hard braking while the legs absorb the impact
  /// and gentle once the robot stands, instead of a wrench the feet cannot hold by friction.
  bool horizontal_with_vertical = false;
  double horizontal_friction_fraction = 1.0;
  int qp_max_iterations = 100;
  LandingSetpoint setpoint;  ///< the default setpoint of a new context
};

/// The landing controller (§III; the SRB balance QP of Cheetah 3, the paper's ref. [15]).
///
/// Each tick, with the feet C in contact (the `contact` input > 0.5), it solves for the ground
/// reaction forces f_i (world frame, i ∈ C) the QP
///   min_f  ‖A f − b‖²_S + α ‖f‖²
///   s.t.   |f_x,i| ≤ μ f_z,i,  |f_y,i| ≤ μ f_z,i,  f_min ≤ f_z,i ≤ f_max       (i ∈ C)
/// with A = [I … I; [p_f,i − p_c]× …] (6 × 3|C|), p_c the whole-body COM of the model, p_f,i the
/// world position of foot i's contact point (contact_depth below its frame), and the desired
/// wrench
///   b = [m (p̈_des − g); I_world ω̇_des],
///   p̈_des = K_p (p_des − p) − K_d ṗ                      (p: base origin, world;
///            horizontally scaled and capped by the normal support, see horizontal_with_vertical),
///   ω̇_des = R (K_R ⊙ e_R − K_ω ⊙ ω_b),  e_R = Log(Rᵀ R_des)   (body axes; safe at any attitude),
///   I_world = R I_b Rᵀ,  R_des = Rz(yaw),  p_des = (x, y, height).
/// (g is the gravity vector, (0, 0, −9.81): −g points up.) The ground is taken flat (normal +z).
/// Joint torques: a stance leg gets τ_leg = −J_legᵀ Rᵀ f_i + G_leg(q) (J_leg = J − [o]× J_ω of
/// LegKinematics at the contact point, o = Rᵀ(−contact_depth e_z): the foot relative to its hip
/// in the base frame; G_leg the leg's rows of the model's
/// generalized gravity, from static equilibrium τ = G_j − J_jᵀ f of the joint rows: without it
/// the legs' own weight, 60 % of the A1's, is pushed into the trunk and it settles high); a swing
/// leg gets zero force and is PD-held at the
/// `q_des` posture, τ = k_p (q_des − q) − k_d q̇, as are joints on no leg. No foot in contact:
/// every leg is PD-held. Any subset of feet works.
///
/// QP failure (status not optimal, e.g. the iteration limit): the controller does not throw. It
/// reuses the last tick's forces if that tick had the same feet in contact, else gravity-sharing
/// forces f_i = (0, 0, clamp(m |g| / |C|, f_min, f_max)); the failure counter in the state
/// (output `qp_failures`) is incremented.
///
/// Ports: inputs `state` (vector, nq + nv of the model), `contact` (vector, num_feet: 1 in
/// contact, 0 not; the ContactDetector's output), `q_des` (vector, num_joints: the posture swing
/// legs are held at); outputs `tau` (vector, num_joints), `grf` (vector, 3·num_feet: the forces
/// commanded, world frame, zero for swing feet), `qp_failures` (vector, 1). All outputs are
/// discrete state updated every `period` (zero before the first update).
/// Parameters: the setpoint, numeric parameter 0 = [x, y, yaw, height] (SetSetpoint); with
/// hold_touchdown_position its (x, y) gives way to the touchdown position once the robot has
/// been airborne and lands (discrete state).
/// Memory: one QP and solver per contact count are allocated with each context (per-context
/// scratch, with the kinematics workspace and the QP's warm start), so the update does not
/// allocate and one controller may run in several contexts at once.
/// Throws: std::invalid_argument from LegKinematics for feet it cannot resolve, and if a
/// parameter is out of range (mass ≤ 0, inertia not symmetric positive definite, μ ≤ 0,
/// f_min < 0 or f_min > f_max, a negative gain, weight, horizontal_friction_fraction or
/// contact_depth, α ≤ 0, qp_max_iterations < 1), naming
/// the parameter.
class LandingQpController final : public LeafSystem {
 public:
  LandingQpController(const multibody::Model& model, const std::vector<std::string>& foot_frames,
                      const LandingQpParameters& parameters = {}, double period = 1e-3);

  const LandingQpParameters& parameters() const { return parameters_; }
  /// The legs (topology and hips; their kinematics workspace is each context's own).
  const LegKinematics& legs() const { return legs_; }
  /// The setpoint of `context` (this block's own context).
  LandingSetpoint GetSetpoint(const Context& context) const;
  void SetSetpoint(Context* context, const LandingSetpoint& setpoint) const;

 private:
  struct Workspace;
  Workspace MakeWorkspace() const;
  void Update(const Context& context, DiscreteValues* next) const;
  // Solves the QP for the `n` feet listed in w->contacts; writes w->forces (3n). Returns false
  // on failure.
  bool SolveForces(int n, const Eigen::Matrix<double, 6, 1>& wrench, Workspace* w) const;

  LandingQpParameters parameters_;
  int num_feet_ = 0;
  LegKinematics legs_;
  int workspace_ = -1;  // the Workspace scratch index
};

}  // namespace caper
