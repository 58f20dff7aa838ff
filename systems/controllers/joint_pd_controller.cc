#include "systems/controllers/joint_pd_controller.h"

#include <stdexcept>

namespace caper {

JointPdController::JointPdController(const JointStateLayout& layout, const Eigen::VectorXd& kp,
                                     const Eigen::VectorXd& kd, double period)
    : layout_(layout), kp_(kp), kd_(kd) {
  set_name("joint_pd");
  const int nj = layout.num_joints;
  if (kp.size() != nj || kd.size() != nj) {
    throw std::invalid_argument("JointPdController: " + std::to_string(nj) +
                                " joints but gains of sizes " + std::to_string(kp.size()) +
                                " (kp) and " + std::to_string(kd.size()) + " (kd)");
  }
  DeclareVectorInputPort("tau_ff", nj);
  DeclareVectorInputPort("q_des", nj);
  DeclareVectorInputPort("v_des", nj);
  DeclareVectorInputPort("state", layout.state_size());
  DeclareDiscreteState(nj);
  DeclareVectorOutputPort(
      "tau", nj,
      [](const Context& c, Eigen::VectorXd* tau) { *tau = c.as_leaf().get_discrete_state(); },
      {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &JointPdController::Update);
}

void JointPdController::Update(const Context& context, DiscreteValues* next) const {
  const int nj = layout_.num_joints;
  const Eigen::VectorXd& state = get_input_port(3).EvalVector(context);
  const auto q = state.segment(layout_.joint_position_offset, nj);
  const auto v = state.segment(layout_.num_positions + layout_.joint_velocity_offset, nj);
  (*next)[0] = get_input_port(0).EvalVector(context) +
               kp_.cwiseProduct(get_input_port(1).EvalVector(context) - q) +
               kd_.cwiseProduct(get_input_port(2).EvalVector(context) - v);
}

}  // namespace caper
