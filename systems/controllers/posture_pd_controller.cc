#include "systems/controllers/posture_pd_controller.h"

#include <stdexcept>

namespace caper {

PosturePdController::PosturePdController(const JointStateLayout& layout, int num_feet, double kp,
                                         double kd, double period)
    : layout_(layout), kp_(kp), kd_(kd) {
  if (num_feet < 0 || kp < 0.0 || kd < 0.0 || !(period > 0.0)) {
    throw std::invalid_argument(
        "PosturePdController: num_feet and the gains must be >= 0 and the period > 0");
  }
  set_name("posture_pd_controller");
  DeclareVectorInputPort("state", layout.state_size());
  DeclareVectorInputPort("contact", num_feet);
  DeclareVectorInputPort("q_des", layout.num_joints);
  DeclareDiscreteState(layout.num_joints);
  DeclareVectorOutputPort(
      "tau", layout.num_joints,
      [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(); },
      {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &PosturePdController::Update);
}

void PosturePdController::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& x = GetInputPort("state").EvalVector(context);
  const Eigen::VectorXd& q_des = GetInputPort("q_des").EvalVector(context);
  const auto q = x.segment(layout_.joint_position_offset, layout_.num_joints);
  const auto qd =
      x.segment(layout_.num_positions + layout_.joint_velocity_offset, layout_.num_joints);
  (*next)[0] = kp_ * (q_des - q) - kd_ * qd;
}

}  // namespace caper
