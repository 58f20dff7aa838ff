#include "systems/controllers/predicted_landing_posture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/math/so3.h"
#include "models/multibody/centroidal.h"
#include "models/multibody/data.h"
#include "models/multibody/leg_inverse_kinematics.h"

namespace caper {
namespace {

// Discrete state groups.
constexpr int kCorrection = 0;  // [Δq_j (num_joints); Δp_f (3·num_feet)]
constexpr int kFrozen = 1;      // [1 once a foot touched down after T_posing]
constexpr int kTarget = 2;      // [computed flag; Δq_j; Δp_f]: the full correction, from T_posing

void RequirePostureSetting(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("PredictedLandingPosture: " + what);
}

}  // namespace

struct PredictedLandingPosture::Workspace {
  LegKinematics legs;
  multibody::Data data;
  Eigen::VectorXd q_ik;
  std::vector<Eigen::Vector3d> plan_offsets;  // d_i: plan's touchdown foot − plan's COM, world
  std::vector<Eigen::Vector3d> plan_feet;     // r_N,i: plan's foot relative to its hip, base
  std::vector<Eigen::Vector3d> targets;       // r_i
};

PredictedLandingPosture::PredictedLandingPosture(
    const multibody::Model& model, const std::vector<std::string>& foot_frames,
    const PredictedLandingPostureParameters& parameters, double period)
    : parameters_(parameters), legs_(model, foot_frames) {
  set_name("landing_posture");
  const PredictedLandingPostureParameters& p = parameters_;
  RequirePostureSetting(std::isfinite(p.velocity_gain) && p.velocity_gain >= 0.0,
                        "velocity_gain must be >= 0");
  RequirePostureSetting(std::isfinite(p.max_foot_shift) && p.max_foot_shift >= 0.0,
                        "max_foot_shift must be >= 0");
  RequirePostureSetting(std::isfinite(p.ramp_time) && p.ramp_time >= 0.0, "ramp_time must be >= 0");
  RequirePostureSetting(p.ik_iterations >= 1, "ik_iterations must be >= 1");
  RequirePostureSetting(legs_.layout().joint_position_offset == 7,
                        "the model needs a floating base (a free joint with a quaternion)");
  for (int i = 0; i < legs_.num_feet(); ++i) {
    RequirePostureSetting(legs_.leg_joints(i).size() == 3,
                          "the leg of '" + legs_.foot_frame(i) + "' has " +
                              std::to_string(legs_.leg_joints(i).size()) + " joints, not 3");
  }
  mass_ = model.TotalMass();
  for (int i = 0; i < legs_.num_feet(); ++i) {
    foot_frames_.push_back(legs_.model().FrameIndex(legs_.foot_frame(i)));
  }

  const int nj = legs_.num_joints(), nf = legs_.num_feet();
  const int nq = legs_.layout().num_positions;
  workspace_ =
      DeclareScratch(Workspace{legs_, multibody::Data(legs_.model()), Eigen::VectorXd::Zero(nq),
                               std::vector<Eigen::Vector3d>(nf, Eigen::Vector3d::Zero()),
                               std::vector<Eigen::Vector3d>(nf, Eigen::Vector3d::Zero()),
                               std::vector<Eigen::Vector3d>(nf, Eigen::Vector3d::Zero())});
  DeclareAbstractInputPort<opt::JointPlan>("joint_plan");
  DeclareVectorInputPort("state", legs_.layout().state_size());
  DeclareVectorInputPort("contact", nf);
  DeclareVectorInputPort("q_des", nj);
  DeclareVectorInputPort("foot_pos_des", 3 * nf);
  DeclareDiscreteState(nj + 3 * nf);
  DeclareDiscreteState(1);
  DeclareDiscreteState(1 + nj + 3 * nf);
  DeclareVectorOutputPort("q_des", nj,
                          [this, nj](const Context& c, Eigen::VectorXd* y) {
                            *y = get_input_port(3).EvalVector(c) +
                                 c.as_leaf().get_discrete_state(kCorrection).head(nj);
                          },
                          {DependencyTicket::Input(3), DependencyTicket::DiscreteState()});
  DeclareVectorOutputPort("foot_pos_des", 3 * nf,
                          [this, nf](const Context& c, Eigen::VectorXd* y) {
                            *y = get_input_port(4).EvalVector(c) +
                                 c.as_leaf().get_discrete_state(kCorrection).tail(3 * nf);
                          },
                          {DependencyTicket::Input(4), DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &PredictedLandingPosture::Update);
}

void PredictedLandingPosture::Update(const Context& context, DiscreteValues* next) const {
  const PredictedLandingPostureParameters& p = parameters_;
  const opt::JointPlan& plan = get_input_port(0).Eval<opt::JointPlan>(context);
  const JointStateLayout& layout = legs_.layout();
  const int nq = layout.num_positions, nv = layout.num_velocities;
  const int nj = layout.num_joints, nf = legs_.num_feet();
  if (plan.num_knots() < 1 || plan.q.rows() != nq || plan.v.rows() != nv || plan.num_feet() != nf) {
    throw std::invalid_argument("PredictedLandingPosture '" + get_name() + "': the plan has " +
                                std::to_string(plan.q.rows()) + " positions and " +
                                std::to_string(plan.num_feet()) + " feet; the model has " +
                                std::to_string(nq) + " and " + std::to_string(nf));
  }
  const double t = context.get_time();
  if (t < plan.posing_time || (*next)[kFrozen][0] > 0.5) return;
  const Eigen::VectorXd& contact = get_input_port(2).EvalVector(context);
  if ((contact.array() > 0.5).any()) {
    (*next)[kFrozen][0] = 1.0;
    return;
  }
  const double blend =
      p.ramp_time > 0.0 ? std::min(1.0, (t - plan.posing_time) / p.ramp_time) : 1.0;
  Eigen::VectorXd& target = (*next)[kTarget];
  if (target[0] > 0.5) {
    (*next)[kCorrection] = blend * target.tail(nj + 3 * nf);
    return;
  }
  Workspace& w = GetScratch<Workspace>(context, workspace_);
  const multibody::Model& model = legs_.model();
  const double g = -model.gravity.z();

  // The plan's touchdown (its last knot): COM, COM velocity, feet.
  const int last = plan.num_knots() - 1;
  const auto q_plan = plan.q.col(last);
  const Eigen::Vector3d plan_base = q_plan.head<3>();
  const Eigen::Matrix3d plan_rotation = math::QuaternionToRotation(q_plan.segment<4>(3));
  const Eigen::Matrix<double, 6, 1> plan_momentum =
      multibody::CentroidalMomentum(model, w.data, q_plan, plan.v.col(last));
  const Eigen::Vector3d plan_com = w.data.com;
  const Eigen::Vector3d plan_com_velocity = plan_momentum.head<3>() / mass_;
  LegKinematics& legs = w.legs;
  legs.Update(q_plan);
  for (int i = 0; i < nf; ++i) {
    w.plan_feet[i] = legs.foot_position(i);
    w.plan_offsets[i] =
        plan_base + plan_rotation * (legs.hip_position(i) + w.plan_feet[i]) - plan_com;
  }

  // The measured flight, predicted to touchdown.
  const Eigen::VectorXd& state = get_input_port(1).EvalVector(context);
  const auto q = state.head(nq);
  const Eigen::Matrix<double, 6, 1> momentum =
      multibody::CentroidalMomentum(model, w.data, q, state.tail(nv));
  const Eigen::Vector3d com = w.data.com;
  const Eigen::Vector3d com_velocity = momentum.head<3>() / mass_;
  const Eigen::Vector3d base = q.head<3>();
  const Eigen::Matrix3d rotation = math::QuaternionToRotation(q.segment<4>(3));
  const Eigen::Vector3d omega = rotation * state.segment<3>(nq + 3);
  const double drop = com.z() - plan_com.z();
  const double discriminant = com_velocity.z() * com_velocity.z() + 2.0 * g * drop;
  // Below the plan's touchdown height with no way up to it: touchdown is now.
  const double tau =
      discriminant >= 0.0 ? std::max(0.0, (com_velocity.z() + std::sqrt(discriminant)) / g) : 0.0;
  const Eigen::Vector3d com_touchdown = com + tau * com_velocity + 0.5 * tau * tau * model.gravity;
  const Eigen::Matrix3d rotation_touchdown = math::Exp(Eigen::Vector3d(tau * omega)) * rotation;
  const Eigen::Vector3d base_touchdown =
      com_touchdown + rotation_touchdown * rotation.transpose() * (base - com);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(math::WrapToPi(math::Heading(rotation_touchdown) -
                                                                math::Heading(plan_rotation)),
                                                 Eigen::Vector3d::UnitZ())
                                   .toRotationMatrix();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  shift.head<2>() = p.velocity_gain * (com_velocity - plan_com_velocity).head<2>();
  if (shift.norm() > p.max_foot_shift) shift *= p.max_foot_shift / shift.norm();
  for (int i = 0; i < nf; ++i) {
    if (p.level_feet) {
      const Eigen::Vector3d foot = com_touchdown + turn * w.plan_offsets[i] + shift;
      w.targets[i] =
          rotation_touchdown.transpose() * (foot - base_touchdown) - legs.hip_position(i);
    } else {
      w.targets[i] = w.plan_feet[i] + rotation_touchdown.transpose() * shift;
    }
  }

  // Each leg's joint angles for its target: the planners' leg IK from the plan's posture, within
  // the limits, with the base at the identity (the world is then the base frame).
  w.q_ik = q_plan;
  w.q_ik.head<7>() << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0;
  multibody::LegIkOptions ik;
  ik.max_iterations = p.ik_iterations;
  for (int i = 0; i < nf; ++i) {
    multibody::SolveLegInverseKinematics(model, w.data, foot_frames_[i],
                                         legs.hip_position(i) + w.targets[i], &w.q_ik, ik);
  }
  legs.Update(w.q_ik);
  if (!w.q_ik.allFinite()) return;  // not computed: tried again at the next tick

  target[0] = 1.0;
  target.segment(1, nj) = w.q_ik.tail(nj) - q_plan.tail(nj);
  for (int i = 0; i < nf; ++i) {
    target.segment<3>(1 + nj + 3 * i) = legs.foot_position(i) - w.plan_feet[i];
  }
  (*next)[kCorrection] = blend * target.tail(nj + 3 * nf);
}

}  // namespace caper
