#include "framework/core/input_port.h"

#include "framework/core/system.h"

namespace caper {

const AbstractValue& InputPort::EvalAbstract(const Context& context) const {
  return get_system().EvalAbstractInput(context, get_index());
}

const Eigen::VectorXd& InputPort::EvalVector(const Context& context) const {
  return EvalAbstract(context).get_value<Eigen::VectorXd>();
}

bool InputPort::HasValue(const Context& context) const {
  return get_system().HasInputValue(context, get_index());
}

FixedInputPortValue& InputPort::FixValue(Context* context, const AbstractValue& value) const {
  return get_system().FixInputPortValue(context, get_index(), value);
}

FixedInputPortValue& InputPort::FixValue(Context* context, const Eigen::VectorXd& value) const {
  return FixValue(context, Value<Eigen::VectorXd>(value));
}

}  // namespace caper
