#include "discrete_pd_controller.h"

namespace caper::examples {

DiscretePdController::DiscretePdController(double period, double kp, double kd, double setpoint)
    : kp_(kp), kd_(kd), setpoint_(setpoint) {
  DeclareVectorInputPort("state", 2);
  DeclareVectorInputPort("feedforward", 1);
  DeclareDiscreteState(1);
  DeclareVectorOutputPort("force", 1, &DiscretePdController::CalcForce,
                          {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &DiscretePdController::Update);
}

void DiscretePdController::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& x = get_input_port(0).EvalVector(context);
  const double feedforward = get_input_port(1).EvalVector(context)[0];
  (*next)[0][0] = feedforward + kp_ * (setpoint_ - x[0]) - kd_ * x[1];
}

void DiscretePdController::CalcForce(const Context& context, Eigen::VectorXd* force) const {
  *force = context.as_leaf().get_discrete_state(0);
}

}  // namespace caper::examples
