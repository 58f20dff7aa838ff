#include "systems/plant/multibody_plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "models/contact/contact_law.h"
#include "models/multibody/aba.h"
#include "models/multibody/kinematics.h"

namespace caper {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return !suffix.empty() && text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

constexpr int kTauPort = 0;

}  // namespace

struct MultibodyPlant::Workspace {
  multibody::Data data;
  Eigen::VectorXd q, v, tau_full;
  std::vector<multibody::Vector6<double>> fext;
  PlantContactResults results;
};

void MultibodyPlantConfig::Validate() const {
  contact.Validate();
  if (!(joint_friction_regularization > 0) || !std::isfinite(joint_friction_regularization)) {
    throw std::invalid_argument(
        "MultibodyPlantConfig: joint_friction_regularization must be positive and finite, not " +
        std::to_string(joint_friction_regularization));
  }
  if (!(quaternion_stabilization >= 0) || !std::isfinite(quaternion_stabilization)) {
    throw std::invalid_argument(
        "MultibodyPlantConfig: quaternion_stabilization must be >= 0 and finite, not " +
        std::to_string(quaternion_stabilization));
  }
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"joint_limit_stiffness", joint_limit_stiffness},
        {"joint_limit_damping", joint_limit_damping}}) {
    if (!(value >= 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("MultibodyPlantConfig: ") + name +
                                  " must be >= 0 and finite, not " + std::to_string(value));
    }
  }
  if (speed_dependent_limits) actuator.TorqueRangeAt(0.0);  // throws on invalid numbers
  if (torque_scale.size() > 0 && !(torque_scale.allFinite() && (torque_scale.array() > 0).all())) {
    throw std::invalid_argument("MultibodyPlantConfig: torque_scale must be positive and finite");
  }
  const LandingWorld& w = landing_world;
  if (w.enabled) {
    if (!std::isfinite(w.after_s) || !std::isfinite(w.height_offset_m) ||
        !std::isfinite(w.friction_coefficient) || !(w.check_period_s > 0)) {
      throw std::invalid_argument(
          "MultibodyPlantConfig: landing_world needs finite after_s, height_offset_m and "
          "friction_coefficient and a positive check_period_s");
    }
    if (w.friction_coefficient >= 0) {
      contact::ContactParameters landing = contact;
      landing.friction_coefficient = w.friction_coefficient;
      landing.Validate();
    }
  }
}

MultibodyPlant::MultibodyPlant(multibody::Model model, contact::Terrain terrain,
                               MultibodyPlantConfig config)
    : model_(std::move(model)), terrain_(std::move(terrain)), default_config_(std::move(config)) {
  set_name("plant");
  default_config_.Validate();
  for (int i = 1; i < model_.njoints; ++i) {
    if (model_.joint_type[i] == multibody::JointType::kFree) {
      if (i != 1 || model_.idx_v[i] != 0) {
        throw std::invalid_argument("MultibodyPlant: the free joint '" + model_.joint_name[i] +
                                    "' must be the root joint");
      }
      free_joint_ = i;
    }
  }
  first_actuated_v_ = free_joint_ > 0 ? 6 : 0;
  num_actuators_ = model_.nv - first_actuated_v_;
  if (default_config_.torque_scale.size() != 0 &&
      default_config_.torque_scale.size() != num_actuators_) {
    throw std::invalid_argument("MultibodyPlant: torque_scale has " +
                                std::to_string(default_config_.torque_scale.size()) +
                                " entries for " + std::to_string(num_actuators_) + " joints");
  }
  FindContactPoints(default_config_.contact_points);

  workspace_ = DeclareScratch(Workspace{
      multibody::Data(model_), Eigen::VectorXd::Zero(model_.nq), Eigen::VectorXd::Zero(model_.nv),
      Eigen::VectorXd::Zero(model_.nv),
      std::vector<multibody::Vector6<double>>(model_.njoints, multibody::Vector6<double>::Zero()),
      MakeResults()});

  DeclareVectorInputPort("tau", num_actuators_);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model_.nq + model_.nv);
  if (free_joint_ > 0) x0[model_.idx_q[free_joint_] + 6] = 1.0;  // w = 1
  DeclareContinuousState(x0);
  DeclareDiscreteState(1);  // the landing world's flag
  DeclareAbstractParameter(default_config_);

  const Prerequisites from_state{DependencyTicket::ContinuousState(),
                                 DependencyTicket::DiscreteState(), DependencyTicket::Parameters()};
  DeclareVectorOutputPort("state", model_.nq + model_.nv, &MultibodyPlant::CalcState,
                          {DependencyTicket::ContinuousState()});
  DeclareVectorOutputPort("contact_forces", 3 * num_feet_, &MultibodyPlant::CalcContactForces,
                          from_state);
  DeclareVectorOutputPort("body_contact", 1, &MultibodyPlant::CalcBodyContact, from_state);
  contact_results_port_ =
      DeclareAbstractOutputPort("contact_results", MakeResults(),
                                &MultibodyPlant::CalcContactResultsOutput, from_state)
          .get_index();
  DeclareVectorOutputPort(
      "landing_world", 1,
      [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(0); },
      {DependencyTicket::DiscreteState()});
  DeclareTimeDerivativesPrerequisites(
      {DependencyTicket::ContinuousState(), DependencyTicket::DiscreteState(),
       DependencyTicket::Input(kTauPort), DependencyTicket::Parameters()});
  // The check runs only in a plant built to switch worlds: every discrete update restarts a
  // multistep integrator, and a plant without a landing world needs none.
  if (default_config_.landing_world.enabled) {
    DeclarePeriodicDiscreteUpdateEvent(default_config_.landing_world.check_period_s, 0.0,
                                       &MultibodyPlant::CheckLandingWorld);
  }
}

bool MultibodyPlant::LandingWorldActive(const Context& context) const {
  return context.as_leaf().get_discrete_state(0)[0] > 0.5;
}

void MultibodyPlant::CheckLandingWorld(const Context& context, DiscreteValues* next) const {
  if (LandingWorldActive(context)) return;
  const LandingWorld& world = GetConfig(context).landing_world;
  if (!world.enabled || context.get_time() < world.after_s) return;
  const PlantContactResults& results =
      EvalOutputFast(context.as_leaf(), contact_results_port_).get_value<PlantContactResults>();
  for (const double distance : results.signed_distance) {
    if (distance <= 0.0) return;  // something still touches: not in the air
  }
  (*next)[0][0] = 1.0;
}

void MultibodyPlant::FindContactPoints(const ContactPointSelection& selection) {
  contact_points_.clear();
  num_feet_ = 0;
  // Feet first (in the model's collision order), so that foot k is contact point k.
  for (int pass = 0; pass < 2; ++pass) {
    const bool feet = pass == 0;
    if (feet ? !selection.feet : !selection.knees) continue;
    const std::string& suffix = feet ? selection.foot_suffix : selection.knee_suffix;
    for (const multibody::CollisionGeometry& g : model_.collisions) {
      if (!EndsWith(g.link, suffix) && !EndsWith(g.name, suffix)) continue;
      if (g.type != multibody::GeometryType::kSphere) {
        // A foot link may carry other shapes only if it also has a sphere; a named one must be
        // a sphere.
        if (EndsWith(g.name, suffix)) {
          throw std::invalid_argument("MultibodyPlant: collision '" + g.name + "' of link '" +
                                      g.link + "' is not a sphere");
        }
        continue;
      }
      if (g.body == 0) continue;  // welded to the world: never moves
      PlantContactPoint point;
      point.kind = feet ? PlantContactPoint::Kind::kFoot : PlantContactPoint::Kind::kKnee;
      point.name = g.name.empty() ? g.link : g.name;
      point.body = g.body;
      point.position = g.placement.translation();
      point.radius = g.radius;
      if (feet) point.foot = num_feet_++;
      contact_points_.push_back(std::move(point));
    }
  }
  if (selection.trunk_corners && model_.njoints > 1) {
    const int root = 1;
    for (const multibody::CollisionGeometry& g : model_.collisions) {
      if (g.body != root || g.type != multibody::GeometryType::kBox) continue;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                                   (corner & 4) ? 1.0 : -1.0);
        PlantContactPoint point;
        point.kind = PlantContactPoint::Kind::kTrunkCorner;
        point.name = (g.name.empty() ? g.link : g.name) + "_corner" + std::to_string(corner);
        point.body = root;
        point.position = g.placement.ActPoint(0.5 * g.size.cwiseProduct(sign));
        contact_points_.push_back(std::move(point));
      }
    }
  }
}

PlantContactResults MultibodyPlant::MakeResults() const {
  const std::size_t n = contact_points_.size();
  PlantContactResults results;
  results.point.assign(n, Eigen::Vector3d::Zero());
  results.velocity.assign(n, Eigen::Vector3d::Zero());
  results.signed_distance.assign(n, 0.0);
  results.normal.assign(n, Eigen::Vector3d::UnitZ());
  results.force.assign(n, Eigen::Vector3d::Zero());
  return results;
}

std::vector<std::string> MultibodyPlant::foot_names() const {
  std::vector<std::string> names;
  for (const PlantContactPoint& p : contact_points_) {
    if (p.foot >= 0) names.push_back(p.name);
  }
  return names;
}

JointStateLayout MultibodyPlant::joint_state_layout() const {
  JointStateLayout layout;
  layout.num_positions = model_.nq;
  layout.num_velocities = model_.nv;
  layout.num_joints = num_actuators_;
  layout.joint_position_offset = free_joint_ > 0 ? 7 : 0;
  layout.joint_velocity_offset = first_actuated_v_;
  return layout;
}

const MultibodyPlantConfig& MultibodyPlant::GetConfig(const Context& context) const {
  return context.as_leaf().get_abstract_parameter<MultibodyPlantConfig>(0);
}

MultibodyPlantConfig& MultibodyPlant::GetMutableConfig(Context* context) const {
  return context->as_leaf().get_mutable_abstract_parameter<MultibodyPlantConfig>(0);
}

void MultibodyPlant::SetDefaultState(Context* context, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v) const {
  if (q.size() != model_.nq || v.size() != model_.nv) {
    throw std::invalid_argument("MultibodyPlant::SetDefaultState: q and v must have " +
                                std::to_string(model_.nq) + " and " + std::to_string(model_.nv) +
                                " entries, not " + std::to_string(q.size()) + " and " +
                                std::to_string(v.size()));
  }
  if (!q.allFinite() || !v.allFinite()) {
    throw std::invalid_argument("MultibodyPlant::SetDefaultState: q and v must be finite");
  }
  Eigen::VectorXd x(model_.nq + model_.nv);
  x << q, v;
  if (free_joint_ > 0) {
    auto quat = x.segment<4>(model_.idx_q[free_joint_] + 3);
    const double norm = quat.norm();
    if (!(norm > 0)) {
      throw std::invalid_argument("MultibodyPlant::SetDefaultState: zero quaternion");
    }
    quat /= norm;
  }
  context->as_leaf().SetContinuousState(x);
}

void MultibodyPlant::LoadState(const Eigen::Ref<const Eigen::VectorXd>& x, Workspace* w) const {
  w->q = x.head(model_.nq);
  w->v = x.tail(model_.nv);
  if (free_joint_ > 0) {
    auto quat = w->q.segment<4>(model_.idx_q[free_joint_] + 3);
    quat /= quat.norm();
  }
}

void MultibodyPlant::CalcContactResults(const MultibodyPlantConfig& config, bool landing_world,
                                        Workspace* w, PlantContactResults* results) const {
  multibody::ForwardKinematics(model_, w->data, w->q, w->v);
  // On the landing world the terrain is offset (queried at the point moved the other way) and
  // may have another friction coefficient.
  const LandingWorld& world = config.landing_world;
  const Eigen::Vector3d terrain_offset(0.0, 0.0, landing_world ? world.height_offset_m : 0.0);
  contact::ContactParameters parameters = config.contact;
  if (landing_world && world.friction_coefficient >= 0) {
    parameters.friction_coefficient = world.friction_coefficient;
  }
  results->body_contact = false;
  for (std::size_t k = 0; k < contact_points_.size(); ++k) {
    const PlantContactPoint& cp = contact_points_[k];
    const multibody::SE3& pose = w->data.oMi[cp.body];
    const Eigen::Vector3d center = pose.ActPoint(cp.position) - terrain_offset;
    const contact::TerrainDistance d = cp.radius > 0
                                           ? terrain_.SignedDistanceToSphere(center, cp.radius)
                                           : terrain_.SignedDistance(center);
    // The deepest point of the sphere, in the body frame, and its velocity.
    const Eigen::Vector3d arm = cp.position - cp.radius * (pose.rotation().transpose() * d.normal);
    const multibody::Vector6<double>& twist = w->data.v[cp.body];
    const Eigen::Vector3d velocity_body = twist.head<3>() + twist.tail<3>().cross(arm);
    results->point[k] = pose.ActPoint(arm);
    results->velocity[k] = pose.rotation() * velocity_body;
    results->signed_distance[k] = d.distance;
    results->normal[k] = d.normal;
    results->force[k] =
        contact::ComputeContactForce(parameters, d.distance, d.normal, results->velocity[k]);
    if (cp.foot < 0 && d.distance < 0.0) results->body_contact = true;
  }
}

void MultibodyPlant::CalcJointTorques(const MultibodyPlantConfig& config,
                                      const Eigen::VectorXd& tau,
                                      const Eigen::Ref<const Eigen::VectorXd>& joint_positions,
                                      const Eigen::Ref<const Eigen::VectorXd>& joint_velocities,
                                      Eigen::Ref<Eigen::VectorXd> tau_joint) const {
  const int q_offset = model_.nq - model_.nv;  // the free joint's quaternion has one more
  const double eps = config.joint_friction_regularization;
  for (int j = 0; j < num_actuators_; ++j) {
    const int iv = first_actuated_v_ + j;
    const double qd = joint_velocities[j];
    double t = tau[j];
    if (config.effort_limits) {
      const double limit = model_.effort_limit[iv];
      if (std::isfinite(limit) && limit > 0) t = std::clamp(t, -limit, limit);
    }
    if (config.speed_dependent_limits) {
      const a1::TorqueRange range = config.actuator.TorqueRangeAt(qd);
      t = std::max(std::min(t, range.upper), range.lower);
    }
    if (config.torque_scale.size() != 0) t *= config.torque_scale[j];
    if (config.joint_damping) t -= model_.damping[iv] * qd;
    if (config.joint_friction) t -= model_.friction[iv] * qd / std::sqrt(qd * qd + eps * eps);
    if (config.joint_limits) {
      const double q = joint_positions[j];
      const double lower = model_.lower_position_limit[iv + q_offset];
      const double upper = model_.upper_position_limit[iv + q_offset];
      const double k = config.joint_limit_stiffness, d = config.joint_limit_damping;
      if (q > upper) t += std::min(0.0, -k * (q - upper) - d * qd);
      if (q < lower) t += std::max(0.0, -k * (q - lower) - d * qd);
    }
    tau_joint[j] = t;
  }
}

void MultibodyPlant::DoCalcTimeDerivatives(const Context& context,
                                           Eigen::Ref<Eigen::VectorXd> derivatives) const {
  const LeafContext& c = context.as_leaf();
  const MultibodyPlantConfig& config = c.get_abstract_parameter<MultibodyPlantConfig>(0);
  const Eigen::VectorXd& x = c.get_continuous_state();
  const Eigen::VectorXd& tau = get_input_port(kTauPort).EvalVector(context);
  const int nv = model_.nv;
  Workspace& w = GetScratch<Workspace>(context, workspace_);
  LoadState(x, &w);
  const Eigen::VectorXd& q = w.q;
  const Eigen::VectorXd& v = w.v;

  // q̇.
  for (int i = 1; i < model_.njoints; ++i) {
    const int iq = model_.idx_q[i], iv = model_.idx_v[i];
    if (model_.joint_type[i] == multibody::JointType::kFree) {
      const Eigen::Vector4d raw = x.segment<4>(iq + 3);  // (x, y, z, w), not normalized
      const Eigen::Vector4d& u = q.segment<4>(iq + 3);
      const Eigen::Matrix3d r = multibody::QuaternionToRotation(u[0], u[1], u[2], u[3]);
      derivatives.segment<3>(iq) = r * v.segment<3>(iv);
      const Eigen::Vector3d omega = v.segment<3>(iv + 3);
      const Eigen::Vector3d qv = raw.head<3>();
      const double stabilization = config.quaternion_stabilization * (1.0 - raw.squaredNorm());
      derivatives.segment<3>(iq + 3) =
          0.5 * (raw[3] * omega + qv.cross(omega)) + stabilization * qv;
      derivatives[iq + 6] = -0.5 * qv.dot(omega) + stabilization * raw[3];
    } else if (model_.nq_joint[i] == 1) {
      derivatives[iq] = v[iv];
    }
  }

  // Contact forces as body-frame spatial forces about each body's origin.
  CalcContactResults(config, LandingWorldActive(context), &w, &w.results);
  for (auto& f : w.fext) f.setZero();
  for (std::size_t k = 0; k < contact_points_.size(); ++k) {
    const Eigen::Vector3d& force = w.results.force[k];
    if (force.x() == 0.0 && force.y() == 0.0 && force.z() == 0.0) continue;
    const int b = contact_points_[k].body;
    const multibody::SE3& pose = w.data.oMi[b];
    const Eigen::Vector3d force_body = pose.rotation().transpose() * force;
    const Eigen::Vector3d arm =
        pose.rotation().transpose() * (w.results.point[k] - pose.translation());
    w.fext[b].head<3>() += force_body;
    w.fext[b].tail<3>() += arm.cross(force_body);
  }

  w.tau_full.head(first_actuated_v_).setZero();
  CalcJointTorques(config, tau, q.tail(num_actuators_), v.tail(num_actuators_),
                   w.tau_full.tail(num_actuators_));

  if (!config.gravity) {
    // The model is const: gravity is removed by adding its weight back as an external force.
    for (int i = 1; i < model_.njoints; ++i) {
      const multibody::SpatialInertia& inertia = model_.inertia[i];
      const Eigen::Vector3d g_body = w.data.oMi[i].rotation().transpose() * model_.gravity;
      // The weight m·g acts at the CoM c: moment about the origin c × m·g = first_moment × g.
      w.fext[i].head<3>() -= inertia.mass() * g_body;
      w.fext[i].tail<3>() -= inertia.first_moment().cross(g_body);
    }
  }
  // The contacts' forward kinematics at (q, v) are ABA's first pass: it does not redo them.
  derivatives.tail(nv) = multibody::AbaFromKinematics(model_, w.data, v, w.tau_full, w.fext);
}

void MultibodyPlant::CalcState(const Context& context, Eigen::VectorXd* state) const {
  *state = context.as_leaf().get_continuous_state();
  if (free_joint_ > 0) {
    auto quat = state->segment<4>(model_.idx_q[free_joint_] + 3);
    quat /= quat.norm();
  }
}

void MultibodyPlant::CalcContactResultsOutput(const Context& context,
                                              PlantContactResults* results) const {
  const LeafContext& c = context.as_leaf();
  Workspace& w = GetScratch<Workspace>(context, workspace_);
  LoadState(c.get_continuous_state(), &w);
  CalcContactResults(c.get_abstract_parameter<MultibodyPlantConfig>(0), LandingWorldActive(context),
                     &w, results);
}

void MultibodyPlant::CalcContactForces(const Context& context, Eigen::VectorXd* forces) const {
  const PlantContactResults& results =
      EvalOutputFast(context.as_leaf(), contact_results_port_).get_value<PlantContactResults>();
  for (std::size_t k = 0; k < contact_points_.size(); ++k) {
    const int foot = contact_points_[k].foot;
    if (foot >= 0) forces->segment<3>(3 * foot) = results.force[k];
  }
}

void MultibodyPlant::CalcBodyContact(const Context& context, Eigen::VectorXd* flag) const {
  const PlantContactResults& results =
      EvalOutputFast(context.as_leaf(), contact_results_port_).get_value<PlantContactResults>();
  (*flag)[0] = results.body_contact ? 1.0 : 0.0;
}

}  // namespace caper
