#include "systems/controllers/landing_qp_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/a1/a1_srb_model.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/rnea.h"

namespace caper {
namespace {

// Discrete state groups.
constexpr int kTau = 0;
constexpr int kGrf = 1;
constexpr int kStatus = 2;  // [qp failures, contact mask of the last tick's forces (num_feet)]
constexpr int kLatch = 3;   // [ticks airborne, latched, x, y]: the touchdown position

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("LandingQpController: " + what);
}

bool NonNegative(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return x.allFinite() && (x.array() >= 0.0).all();
}

void Validate(const LandingQpParameters& p) {
  Require(p.mass > 0.0 && std::isfinite(p.mass), "mass must be positive");
  Require(p.inertia.allFinite() &&
              (p.inertia - p.inertia.transpose()).norm() <= 1e-9 * p.inertia.norm() &&
              Eigen::LLT<Eigen::Matrix3d>(p.inertia).info() == Eigen::Success,
          "inertia must be symmetric positive definite");
  Require(p.gravity.allFinite(), "gravity must be finite");
  Require(p.friction_coefficient > 0.0, "friction_coefficient must be positive");
  Require(p.min_normal_force >= 0.0 && p.min_normal_force <= p.max_normal_force,
          "need 0 <= min_normal_force <= max_normal_force");
  Require(NonNegative(p.kp_position) && NonNegative(p.kd_position), "position gains must be >= 0");
  Require(NonNegative(p.kp_orientation) && NonNegative(p.kd_orientation),
          "orientation gains must be >= 0");
  Require(NonNegative(p.wrench_weights), "wrench_weights must be >= 0");
  Require(p.force_weight > 0.0 && std::isfinite(p.force_weight), "force_weight must be > 0");
  Require(p.swing_kp >= 0.0 && p.swing_kd >= 0.0, "swing gains must be >= 0");
  Require(p.qp_max_iterations >= 1, "qp_max_iterations must be >= 1");
  Require(std::isfinite(p.contact_depth) && p.contact_depth >= 0.0, "contact_depth must be >= 0");
  Require(std::isfinite(p.horizontal_friction_fraction) && p.horizontal_friction_fraction >= 0.0,
          "horizontal_friction_fraction must be >= 0");
}

Eigen::VectorXd SetpointVector(const LandingSetpoint& s) {
  return Eigen::Vector4d(s.x, s.y, s.yaw, s.height);
}

}  // namespace

// Everything an update writes besides the discrete state: the kinematics, and one QP, solver
// (with its warm start) and solution per number of feet in contact (index n − 1).
struct LandingQpController::Workspace {
  LegKinematics legs;
  multibody::Data data;
  Eigen::VectorXd q;
  std::vector<int> contacts;
  std::vector<Eigen::Vector3d> arms;  // p_f,i − p_c (world), per foot
  std::vector<Eigen::MatrixXd> a, sa;
  std::vector<opt::DenseQp> qps;
  std::vector<opt::DenseQpSolver> solvers;
  std::vector<opt::DenseQpSolution> solutions;
  Eigen::VectorXd forces;  // 3·num_feet, the solution for the feet in `contacts`
};

LandingQpParameters::LandingQpParameters()
    : mass(a1::MakeA1SrbModel(a1::A1SrbInertia::kCompositeStanding).mass()),
      inertia(a1::MakeA1SrbModel(a1::A1SrbInertia::kCompositeStanding).inertia()) {
  const a1::A1Parameters a1;
  friction_coefficient = a1.friction_coefficient;
  min_normal_force = a1.min_normal_force;
  max_normal_force = a1.max_normal_force;
  contact_depth = a1.foot_radius;
  setpoint.height = a1.standing_height;
}

LandingQpController::LandingQpController(const multibody::Model& model,
                                         const std::vector<std::string>& foot_frames,
                                         const LandingQpParameters& parameters, double period)
    : parameters_(parameters),
      num_feet_(static_cast<int>(foot_frames.size())),
      legs_(model, foot_frames) {
  set_name("landing_qp");
  Validate(parameters_);
  Require(legs_.layout().joint_position_offset == 7,
          "the model needs a floating base (a free joint with a quaternion)");
  workspace_ = DeclareScratch(MakeWorkspace());
  const int nj = legs_.num_joints();
  DeclareVectorInputPort("state", legs_.layout().state_size());
  DeclareVectorInputPort("contact", num_feet_);
  DeclareVectorInputPort("q_des", nj);
  DeclareDiscreteState(nj);
  DeclareDiscreteState(3 * num_feet_);
  DeclareDiscreteState(1 + num_feet_);
  DeclareDiscreteState(4);
  DeclareNumericParameter(SetpointVector(parameters_.setpoint));
  const int groups[] = {kTau, kGrf};
  const char* names[] = {"tau", "grf"};
  const int sizes[] = {nj, 3 * num_feet_};
  for (int k = 0; k < 2; ++k) {
    const int group = groups[k];
    DeclareVectorOutputPort(names[k], sizes[k],
                            [group](const Context& c, Eigen::VectorXd* y) {
                              *y = c.as_leaf().get_discrete_state(group);
                            },
                            {DependencyTicket::DiscreteState()});
  }
  DeclareVectorOutputPort("qp_failures", 1,
                          [](const Context& c, Eigen::VectorXd* y) {
                            (*y)[0] = c.as_leaf().get_discrete_state(kStatus)[0];
                          },
                          {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &LandingQpController::Update);
}

LandingQpController::Workspace LandingQpController::MakeWorkspace() const {
  Workspace w{legs_,
              multibody::Data(legs_.model()),
              Eigen::VectorXd::Zero(legs_.model().nq),
              {},
              std::vector<Eigen::Vector3d>(num_feet_, Eigen::Vector3d::Zero()),
              {},
              {},
              {},
              {},
              {},
              Eigen::VectorXd::Zero(3 * num_feet_)};
  w.contacts.reserve(num_feet_);
  opt::DenseQpSolver::Options options;
  options.max_iterations = parameters_.qp_max_iterations;
  for (int n = 1; n <= num_feet_; ++n) {
    w.a.push_back(Eigen::MatrixXd::Zero(6, 3 * n));
    w.sa.push_back(Eigen::MatrixXd::Zero(6, 3 * n));
    opt::DenseQp qp;
    qp.Resize(3 * n, 0, 4 * n);
    const double mu = parameters_.friction_coefficient;
    for (int i = 0; i < n; ++i) {
      // ±f_x − μ f_z ≤ 0, ±f_y − μ f_z ≤ 0.
      for (int axis = 0; axis < 2; ++axis) {
        for (int sign = 0; sign < 2; ++sign) {
          const int row = 4 * i + 2 * axis + sign;
          qp.inequality_matrix(row, 3 * i + axis) = sign == 0 ? 1.0 : -1.0;
          qp.inequality_matrix(row, 3 * i + 2) = -mu;
        }
      }
      qp.lower[3 * i + 2] = parameters_.min_normal_force;
      qp.upper[3 * i + 2] = parameters_.max_normal_force;
    }
    w.qps.push_back(std::move(qp));
    w.solvers.emplace_back(3 * n, 0, 4 * n, options);
    opt::DenseQpSolution solution;
    solution.x = Eigen::VectorXd::Zero(3 * n);
    solution.inequality_multipliers = Eigen::VectorXd::Zero(4 * n);
    solution.bound_multipliers = Eigen::VectorXd::Zero(3 * n);
    solution.equality_multipliers = Eigen::VectorXd::Zero(0);
    w.solutions.push_back(std::move(solution));
  }
  return w;
}

LandingSetpoint LandingQpController::GetSetpoint(const Context& context) const {
  const Eigen::VectorXd& s = context.as_leaf().get_numeric_parameter(0);
  return {s[0], s[1], s[2], s[3]};
}

void LandingQpController::SetSetpoint(Context* context, const LandingSetpoint& setpoint) const {
  context->as_leaf().get_mutable_numeric_parameter(0) = SetpointVector(setpoint);
}

bool LandingQpController::SolveForces(int n, const Eigen::Matrix<double, 6, 1>& wrench,
                                      Workspace* w) const {
  Eigen::MatrixXd& a = w->a[n - 1];
  Eigen::MatrixXd& sa = w->sa[n - 1];
  opt::DenseQp& qp = w->qps[n - 1];
  for (int k = 0; k < n; ++k) {
    a.block<3, 3>(0, 3 * k).setIdentity();
    a.block<3, 3>(3, 3 * k) = math::Hat(w->arms[w->contacts[k]]);
  }
  sa = parameters_.wrench_weights.asDiagonal() * a;
  // ½ fᵀ H f + gᵀ f with H = Aᵀ S A + α I, g = −Aᵀ S b (the cost above, halved).
  qp.hessian.noalias() = a.transpose().lazyProduct(sa);
  qp.hessian.diagonal().array() += parameters_.force_weight;
  qp.gradient.noalias() = -sa.transpose().lazyProduct(wrench);
  opt::DenseQpSolution& solution = w->solutions[n - 1];
  const opt::QpStatus status = w->solvers[n - 1].Solve(qp, solution);
  if (status != opt::QpStatus::kOptimal || !solution.x.allFinite()) {
    w->solvers[n - 1].ResetWarmStart();
    return false;
  }
  w->forces.head(3 * n) = solution.x;
  return true;
}

void LandingQpController::Update(const Context& context, DiscreteValues* next) const {
  const LandingQpParameters& p = parameters_;
  const JointStateLayout& layout = legs_.layout();
  const int nq = layout.num_positions, nj = layout.num_joints;
  const Eigen::VectorXd& state = get_input_port(0).EvalVector(context);
  const Eigen::VectorXd& contact = get_input_port(1).EvalVector(context);
  const Eigen::VectorXd& q_des = get_input_port(2).EvalVector(context);
  const Eigen::VectorXd& setpoint = context.as_leaf().get_numeric_parameter(0);
  Workspace& w = GetScratch<Workspace>(context, workspace_);
  Eigen::VectorXd& q = w.q;
  q = state.head(nq);
  const auto q_j = state.segment(layout.joint_position_offset, nj);
  const auto qd_j = state.segment(nq + layout.joint_velocity_offset, nj);

  // Trunk state (world): position, rotation, velocity; body-frame angular velocity.
  const Eigen::Vector3d position = q.head<3>();
  const Eigen::Matrix3d rotation = math::QuaternionToRotation(q.segment<4>(3));
  const Eigen::Vector3d velocity = rotation * state.segment<3>(nq);
  const Eigen::Vector3d omega_body = state.segment<3>(nq + 3);

  // The horizontal setpoint: latched where the trunk is at touchdown, if asked to.
  Eigen::Vector3d position_des(setpoint[0], setpoint[1], setpoint[3]);
  Eigen::VectorXd& latch = (*next)[kLatch];
  if (p.hold_touchdown_position) {
    const bool any_contact = (contact.array() > 0.5).any();
    // Airborne: no foot in contact for 40 ticks in a row. A flight lasts 150+ ms; a robot set
    // down with its feet exactly on the surface is also without contact until the compliant
    // contact has sunk it (10-20 ms), and a shorter count latched the start position there.
    constexpr double kFlightTicks = 40.0;
    if (latch[1] < 0.5) {
      if (!any_contact) {
        latch[0] += 1.0;
      } else if (latch[0] >= kFlightTicks) {
        latch << latch[0], 1.0, position.x(), position.y();
      } else {
        latch[0] = 0.0;
      }
    }
    if (latch[1] > 0.5) position_des.head<2>() = latch.tail<2>();
  }

  // Desired wrench b.
  const Eigen::Matrix3d rotation_des =
      Eigen::AngleAxisd(setpoint[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d acceleration_des =
      p.kp_position.cwiseProduct(position_des - position) - p.kd_position.cwiseProduct(velocity);
  if (p.horizontal_with_vertical) {
    const double g = -p.gravity.z();
    const double support = std::max(0.0, g + acceleration_des.z());
    acceleration_des.head<2>() *= support / g;
    const double limit = p.horizontal_friction_fraction * p.friction_coefficient * support;
    const double horizontal = acceleration_des.head<2>().norm();
    if (horizontal > limit) acceleration_des.head<2>() *= limit / horizontal;
  }
  const Eigen::Vector3d rotation_error = math::RotationError(rotation, rotation_des);
  const Eigen::Vector3d angular_acceleration_des =
      rotation *
      (p.kp_orientation.cwiseProduct(rotation_error) - p.kd_orientation.cwiseProduct(omega_body));
  const Eigen::Matrix3d inertia_world = rotation * p.inertia * rotation.transpose();
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = p.mass * (acceleration_des - p.gravity);
  wrench.tail<3>() = inertia_world * angular_acceleration_des;

  // Kinematics: legs (base frame), COM and foot positions (world).
  LegKinematics& legs = w.legs;
  legs.Update(q);
  const Eigen::Vector3d com = multibody::CenterOfMass(legs.model(), w.data, q);
  w.contacts.clear();
  for (int i = 0; i < num_feet_; ++i) {
    w.arms[i] = position + rotation * (legs.hip_position(i) + legs.foot_position(i)) - com;
    w.arms[i].z() -= p.contact_depth;
    if (contact[i] > 0.5) w.contacts.push_back(i);
  }
  const int n = static_cast<int>(w.contacts.size());

  Eigen::VectorXd& status = (*next)[kStatus];
  Eigen::VectorXd& grf = (*next)[kGrf];
  if (n > 0 && !SolveForces(n, wrench, &w)) {
    status[0] += 1.0;
    bool same_set = true;
    for (int i = 0; i < num_feet_; ++i) {
      same_set = same_set && (status[1 + i] > 0.5) == (contact[i] > 0.5);
    }
    for (int k = 0; k < n; ++k) {
      const int i = w.contacts[k];
      if (same_set) {
        w.forces.segment<3>(3 * k) = grf.segment<3>(3 * i);  // the last tick's forces
      } else {
        const double share =
            std::clamp(p.mass * p.gravity.norm() / n, p.min_normal_force, p.max_normal_force);
        w.forces.segment<3>(3 * k) = Eigen::Vector3d(0.0, 0.0, share);
      }
    }
  }
  grf.setZero();
  for (int k = 0; k < n; ++k) grf.segment<3>(3 * w.contacts[k]) = w.forces.segment<3>(3 * k);
  for (int i = 0; i < num_feet_; ++i) status[1 + i] = contact[i] > 0.5 ? 1.0 : 0.0;

  // Torques: −J_legᵀ Rᵀ f + G_leg on stance legs, joint PD elsewhere.
  Eigen::VectorXd& tau = (*next)[kTau];
  const Eigen::VectorXd& gravity_torques =
      multibody::ComputeGeneralizedGravity(legs.model(), w.data, q);
  for (int j = 0; j < nj; ++j) {
    const int leg = legs_.leg_of_joint(j);
    if (leg >= 0 && contact[leg] > 0.5) continue;
    tau[j] = p.swing_kp * (q_des[j] - q_j[j]) - p.swing_kd * qd_j[j];
  }
  // The contact point's offset from the foot frame, base frame, and its leg Jacobian's columns.
  const Eigen::Matrix3d offset_hat = math::Hat(
      Eigen::Vector3d(rotation.transpose() * Eigen::Vector3d(0.0, 0.0, -p.contact_depth)));
  for (const int i : w.contacts) {
    const Eigen::Vector3d force_base = rotation.transpose() * grf.segment<3>(3 * i);
    const Eigen::Matrix3Xd& jacobian = legs.jacobian(i);
    const Eigen::Matrix3Xd& angular = legs.angular_jacobian(i);
    const std::vector<int>& joints = legs.leg_joints(i);
    for (int k = 0; k < static_cast<int>(joints.size()); ++k) {
      const Eigen::Vector3d column = jacobian.col(k) - offset_hat * angular.col(k);
      tau[joints[k]] = -column.dot(force_base);
      if (p.leg_gravity_compensation) {
        tau[joints[k]] += gravity_torques[layout.joint_velocity_offset + joints[k]];
      }
    }
  }
}

}  // namespace caper
