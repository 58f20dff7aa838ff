#include "framework/core/output_port.h"

#include "framework/core/system.h"

namespace caper {

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  return get_system().EvalAbstractOutput(context, get_index());
}

const Eigen::VectorXd& OutputPort::EvalVector(const Context& context) const {
  return EvalAbstract(context).get_value<Eigen::VectorXd>();
}

}  // namespace caper
