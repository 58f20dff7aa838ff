#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "models/a1/a1_parameters.h"
#include "models/contact/contact_parameters.h"
#include "models/contact/terrain.h"
#include "models/multibody/data.h"
#include "models/multibody/model.h"
#include "systems/controllers/joint_pd_controller.h"

namespace caper {

/// Which of the model's collision shapes become contact points. Chosen at construction (they fix
/// the size of `contact_forces`); changing them in a context's parameter has no effect.
struct ContactPointSelection {
  /// Feet: every collision sphere whose link name or collision name ends with `foot_suffix`.
  bool feet = true;
  std::string foot_suffix = "_foot";
  /// Knees: every collision sphere whose link name or collision name ends with `knee_suffix`.
  bool knees = true;
  std::string knee_suffix = "_knee";
  /// Trunk corners: the 8 corners (points, radius 0) of every collision box on the root body
  /// (the body of the free joint, or of the first joint).
  bool trunk_corners = true;
};

/// A world that changes while the robot is in the air: once the time is at least `after_s` and
/// no contact point touches the terrain (checked every `check_period_s`), the terrain is
/// `height_offset_m` higher (negative: lower) and its friction coefficient `friction_coefficient`
/// (negative: unchanged). It models a landing surface that is not the one planned for (higher or
/// lower, more or less slippery) without a second terrain: in the air nothing touches the ground,
/// so the switch is not felt until touchdown. Off unless `enabled`.
struct LandingWorld {
  bool enabled = false;
  double after_s = 0.0;
  double height_offset_m = 0.0;
  double friction_coefficient = -1.0;
  double check_period_s = 1e-3;
};

/// The plant's settings. All but `contact_points` and `landing_world.enabled` live in the
/// context as abstract parameter 0 and may be changed there between runs. Units SI.
struct MultibodyPlantConfig {
  /// Hunt-Crossley stiffness k (N/m^1.5) and dissipation d (s/m), Coulomb μ (-), friction
  /// regularization v_ε (m/s): see models/contact/contact_parameters.h.
  contact::ContactParameters contact;
  ContactPointSelection contact_points;
  /// Viscous joint damping from the URDF's <dynamics damping> (N·m·s/rad or N·s/m).
  bool joint_damping = true;
  /// Coulomb joint friction from the URDF's <dynamics friction> (N·m or N), regularized as
  /// f·q̇/sqrt(q̇² + ε²) with ε = `joint_friction_regularization` (rad/s or m/s): below ε the
  /// friction acts as the damper f/ε (0.2 N·m / 0.01 rad/s = 20 N·m·s/rad for the A1).
  bool joint_friction = true;
  double joint_friction_regularization = 0.01;
  /// Saturate tau at the URDF's effort limits (|τ_j| <= effort_j, N·m or N).
  bool effort_limits = true;
  /// Motor strength: joint j delivers torque_scale[j] times the (saturated) command, e.g. 0.9 for
  /// a motor 10 % weaker than its model. Empty: 1 for every joint; else one positive entry per
  /// actuated joint.
  Eigen::VectorXd torque_scale;
  /// Also limit tau to the speed-dependent range `actuator.TorqueRangeAt(q̇_j)` of the motor's
  /// voltage model (same model on every joint), off by default. Where that range is empty (a joint
  /// driven beyond its no-load speed) the torque is the strongest braking torque the gearbox cap
  /// allows.
  bool speed_dependent_limits = false;
  a1::ActuatorModel actuator;
  /// Joint stops at the URDF's position limits (the A1's calf cannot fold past −2.70 rad): beyond
  /// a limit the joint feels τ = −k (q − q_limit) − d q̇, never pulling it back past the limit.
  /// Infinite limits have no stop.
  bool joint_limits = true;
  double joint_limit_stiffness = 1000.0;  ///< k (N·m/rad or N/m)
  double joint_limit_damping = 10.0;      ///< d (N·m·s/rad or N·s/m)
  /// Use the model's gravity (Model::gravity, m/s²); false: no gravity.
  bool gravity = true;
  /// Gain λ (1/s) of the quaternion-norm stabilization term λ(1 − |quat|²)·quat in the free
  /// joint's quaternion rate (see MultibodyPlant).
  double quaternion_stabilization = 10.0;
  LandingWorld landing_world;

  /// Throws std::invalid_argument naming the field when a value is invalid (contact parameters
  /// as ContactParameters::Validate; ε > 0; λ >= 0; the actuator's numbers positive when
  /// speed_dependent_limits).
  void Validate() const;
};

/// What the plant knows about one contact point.
struct PlantContactPoint {
  enum class Kind { kFoot, kKnee, kTrunkCorner };
  Kind kind = Kind::kFoot;
  std::string name;  ///< the collision (or link) name, + corner index
  int body = 0;      ///< the body holding it
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< sphere centre / corner, body frame (m)
  double radius = 0.0;                                 ///< sphere radius (m), 0 for a corner
  int foot = -1;                                       ///< index among the feet, -1 if not a foot
};

/// The contact state at one configuration, per contact point (in the plant's contact_points()
/// order), world frame. Computed once per state (the `contact_results` output) and shared by
/// `contact_forces` and `body_contact`.
struct PlantContactResults {
  std::vector<Eigen::Vector3d> point;     ///< where the force acts: the sphere's deepest point (m)
  std::vector<Eigen::Vector3d> velocity;  ///< that point's velocity (m/s)
  std::vector<double> signed_distance;    ///< to the terrain (m), < 0 when penetrating
  std::vector<Eigen::Vector3d> normal;    ///< terrain outward normal
  std::vector<Eigen::Vector3d> force;     ///< on the body (N)
  bool body_contact = false;              ///< a point that is not a foot penetrates the terrain
};

/// A rigid multibody (any URDF model; see MakeA1Plant for the A1) with compliant contact against a
/// static terrain, as a block with continuous state x = [q; v] (nq + nv).
///
/// Ports:
/// - input `tau` (vector, num_actuators = nv minus the free joint's 6): the joint torques (forces
///   for prismatic joints) in v order;
/// - output `state` (vector, nq + nv): [q; v] with the free joint's quaternion normalized;
/// - output `contact_forces` (vector, 3·num_feet): the world-frame force of the terrain on each
///   foot, [f_x, f_y, f_z] per foot in contact_points() order of the feet;
/// - output `body_contact` (vector, 1): 1 when a contact point that is not a foot (knee, trunk
///   corner) penetrates the terrain, i.e. the robot crashed; else 0;
/// - output `contact_results` (abstract PlantContactResults): every contact point's geometry and
///   force;
/// - output `landing_world` (vector, 1): 1 once the config's LandingWorld has switched in, else 0.
/// The three contact outputs come from one cached computation; all outputs depend on the
/// continuous state (and the parameters) only, so there is no direct feedthrough from `tau`.
///
/// Dynamics. With quat normalized to û = quat/|quat| wherever it is used (kinematics, outputs):
/// - q̇: 1-dof joints q̇_j = v_j; free joint ṗ = R(û) v_lin (v_lin in the base frame) and
///   d(quat)/dt = ½ quat ⊗ (ω, 0) + λ(1 − |quat|²) quat, quaternions (x, y, z, w). The first term
///   is tangent to the sphere |quat| = const, so the exact flow keeps the norm; the integrator's
///   drift is pulled back to 1 by the second at rate 2λ (config.quaternion_stabilization), and
///   never reaches the dynamics, which see û.
/// - v̇ = ABA(q, v, τ_joint, f_ext). Contact: after one forward-kinematics pass, for each point
///   (sphere centre c, radius r, on body b) the terrain gives the signed distance φ and the
///   normal n of the sphere; the force f = ComputeContactForce(φ, n, velocity of c − r·n)
///   (Hunt-Crossley normal force k δ^1.5 (1 + d δ̇), δ = −φ, and regularized Coulomb friction)
///   acts at c − r·n and is added to f_ext of body b (body frame, moment about b's origin).
/// - τ_joint = s_j sat(τ) − b_j q̇_j − f_j q̇_j / sqrt(q̇_j² + ε²) with b_j, f_j the URDF's damping
///   and friction (each switchable), sat the effort and optional speed-dependent limits and s_j
///   the motor strength (config.torque_scale).
/// - Landing world (config.landing_world): a discrete state flag, set by a periodic check, that
///   offsets the terrain and changes its friction for every later evaluation.
///
/// Time derivatives depend on the continuous state, the `tau` input and the parameters only, so a
/// simulator restarts its integrator only when the torque (or a parameter) changes.
///
/// Touchdown: the contact force grows continuously from 0 at first touch, so an error-controlled
/// integrator sees it within the step the controllers' events impose (0.1 ms at 10 kHz: 0.63 mm of
/// travel at 6.3 m/s, against 1.6 mm of static penetration); without events, cap the step
/// (IntegratorSettings::max_step) or a free fall may step over the contact.
///
/// The derivatives' and outputs' workspace (kinematics data, forces) is per-context scratch,
/// allocated with the context: one plant can be evaluated in several contexts on several threads
/// at once, and an evaluation does not allocate.
///
/// Throws: std::invalid_argument from the constructor when the config is invalid, when the model
/// has a free joint that is not the root, or when a foot or knee collision shape is not a sphere;
/// from the setters when a vector has the wrong size or is not finite.
class MultibodyPlant final : public LeafSystem {
 public:
  MultibodyPlant(multibody::Model model, contact::Terrain terrain,
                 MultibodyPlantConfig config = {});

  const multibody::Model& model() const { return model_; }
  const contact::Terrain& terrain() const { return terrain_; }
  const std::vector<PlantContactPoint>& contact_points() const { return contact_points_; }
  int num_feet() const { return num_feet_; }
  int num_actuators() const { return num_actuators_; }
  /// The foot contact points' names, in `contact_forces` order.
  std::vector<std::string> foot_names() const;
  /// Where the joints sit in `state` (for the controllers).
  JointStateLayout joint_state_layout() const;

  /// The config this plant was built with (its context copy is abstract parameter 0).
  const MultibodyPlantConfig& default_config() const { return default_config_; }
  const MultibodyPlantConfig& GetConfig(const Context& context) const;
  MultibodyPlantConfig& GetMutableConfig(Context* context) const;

  /// Sets x = [q; v] in this plant's (leaf) context; the quaternion is normalized.
  void SetDefaultState(Context* context, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  /// The joint torque after the limits, damping, friction and joint stops, τ_joint above (size
  /// num_actuators), at joint positions `joint_positions` and speeds `joint_velocities`.
  void CalcJointTorques(const MultibodyPlantConfig& config, const Eigen::VectorXd& tau,
                        const Eigen::Ref<const Eigen::VectorXd>& joint_positions,
                        const Eigen::Ref<const Eigen::VectorXd>& joint_velocities,
                        Eigen::Ref<Eigen::VectorXd> tau_joint) const;

 private:
  struct Workspace;
  void DoCalcTimeDerivatives(const Context& context,
                             Eigen::Ref<Eigen::VectorXd> derivatives) const override;
  void CalcState(const Context& context, Eigen::VectorXd* state) const;
  void CalcContactResultsOutput(const Context& context, PlantContactResults* results) const;
  void CalcContactForces(const Context& context, Eigen::VectorXd* forces) const;
  void CalcBodyContact(const Context& context, Eigen::VectorXd* flag) const;
  // The contact state at the workspace's (q, v) into `results`, with the workspace's kinematics,
  // on the landing world when `landing_world`.
  void CalcContactResults(const MultibodyPlantConfig& config, bool landing_world, Workspace* w,
                          PlantContactResults* results) const;
  bool LandingWorldActive(const Context& context) const;
  void CheckLandingWorld(const Context& context, DiscreteValues* next) const;
  // w->q = q with the free joint's quaternion normalized; w->v = v.
  void LoadState(const Eigen::Ref<const Eigen::VectorXd>& x, Workspace* w) const;
  void FindContactPoints(const ContactPointSelection& selection);
  PlantContactResults MakeResults() const;

  multibody::Model model_;
  contact::Terrain terrain_;
  MultibodyPlantConfig default_config_;
  std::vector<PlantContactPoint> contact_points_;
  int num_feet_ = 0;
  int num_actuators_ = 0;
  int free_joint_ = -1;       // the free joint's index, -1 if none
  int first_actuated_v_ = 0;  // v index of the first actuated coordinate
  int contact_results_port_ = -1;
  int workspace_ = -1;  // the Workspace scratch index
};

}  // namespace caper
