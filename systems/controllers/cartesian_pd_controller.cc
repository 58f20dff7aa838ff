#include "systems/controllers/cartesian_pd_controller.h"

#include <stdexcept>

namespace caper {

CartesianPdController::CartesianPdController(const multibody::Model& model,
                                             const std::vector<std::string>& foot_frames,
                                             const Eigen::Vector3d& kp, const Eigen::Vector3d& kd,
                                             double period)
    : legs_(model, foot_frames), kp_(kp), kd_(kd) {
  set_name("cartesian_pd");
  if (!kp.allFinite() || !kd.allFinite() || (kp.array() < 0).any() || (kd.array() < 0).any()) {
    throw std::invalid_argument("CartesianPdController: gains must be finite and non-negative");
  }
  const int nf3 = 3 * legs_.num_feet(), nj = legs_.num_joints();
  DeclareVectorInputPort("foot_pos_des", nf3);
  DeclareVectorInputPort("foot_vel_des", nf3);
  DeclareVectorInputPort("tau_des", nj);
  DeclareVectorInputPort("state", legs_.layout().state_size());
  DeclareDiscreteState(nj);
  DeclareVectorOutputPort(
      "tau_ff", nj,
      [](const Context& c, Eigen::VectorXd* tau) { *tau = c.as_leaf().get_discrete_state(); },
      {DependencyTicket::DiscreteState()});
  legs_scratch_ = DeclareScratch(legs_);
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &CartesianPdController::Update);
}

void CartesianPdController::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& p_des = get_input_port(0).EvalVector(context);
  const Eigen::VectorXd& v_des = get_input_port(1).EvalVector(context);
  const Eigen::VectorXd& state = get_input_port(3).EvalVector(context);
  const JointStateLayout& layout = legs_.layout();
  const auto qd_j =
      state.segment(layout.num_positions + layout.joint_velocity_offset, layout.num_joints);
  LegKinematics& legs = GetScratch<LegKinematics>(context, legs_scratch_);
  legs.Update(state.head(layout.num_positions));
  Eigen::VectorXd& tau = (*next)[0];
  tau = get_input_port(2).EvalVector(context);
  for (int foot = 0; foot < legs.num_feet(); ++foot) {
    const Eigen::Vector3d force =
        kp_.cwiseProduct(p_des.segment<3>(3 * foot) - legs.foot_position(foot)) +
        kd_.cwiseProduct(v_des.segment<3>(3 * foot) - legs.FootVelocity(foot, qd_j));
    const Eigen::Matrix3Xd& jacobian = legs.jacobian(foot);
    const std::vector<int>& joints = legs.leg_joints(foot);
    for (int k = 0; k < static_cast<int>(joints.size()); ++k) {
      tau[joints[k]] += jacobian.col(k).dot(force);
    }
  }
}

}  // namespace caper
