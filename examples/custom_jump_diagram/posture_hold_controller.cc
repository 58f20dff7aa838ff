#include "examples/custom_jump_diagram/posture_hold_controller.h"

namespace caper::examples {

PostureHoldController::PostureHoldController(const JointStateLayout& layout, int num_feet,
                                             double kp, double kd, double period)
    : layout_(layout), kp_(kp), kd_(kd) {
  set_name("posture_hold_controller");
  DeclareVectorInputPort("state", layout.state_size());
  DeclareVectorInputPort("contact", num_feet);
  DeclareVectorInputPort("q_des", layout.num_joints);
  DeclareDiscreteState(layout.num_joints);
  DeclareVectorOutputPort(
      "tau", layout.num_joints,
      [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(); },
      {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &PostureHoldController::Update);
}

void PostureHoldController::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& x = get_input_port(0).EvalVector(context);
  const Eigen::VectorXd& q_des = get_input_port(2).EvalVector(context);
  const auto q = x.segment(layout_.joint_position_offset, layout_.num_joints);
  const auto qd =
      x.segment(layout_.num_positions + layout_.joint_velocity_offset, layout_.num_joints);
  (*next)[0] = kp_ * (q_des - q) - kd_ * qd;
}

}  // namespace caper::examples
