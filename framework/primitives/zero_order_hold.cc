#include "framework/primitives/zero_order_hold.h"

namespace caper {

ZeroOrderHold::ZeroOrderHold(double period, int size, double offset)
    : ZeroOrderHold(period, Eigen::VectorXd::Zero(size), offset) {}

ZeroOrderHold::ZeroOrderHold(double period, const Eigen::VectorXd& initial_output, double offset) {
  const int size = static_cast<int>(initial_output.size());
  DeclareVectorInputPort("u", size);
  DeclareDiscreteState(initial_output);
  DeclareVectorOutputPort("y", size, &ZeroOrderHold::CalcOutput,
                          {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, offset, &ZeroOrderHold::Sample);
}

void ZeroOrderHold::Sample(const Context& context, DiscreteValues* next) const {
  (*next)[0] = get_input_port(0).EvalVector(context);
}

void ZeroOrderHold::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.as_leaf().get_discrete_state(0);
}

}  // namespace caper
