#include "framework/primitives/port_switch.h"

#include <cmath>
#include <stdexcept>

namespace caper {

PortSwitch::PortSwitch(int size, std::vector<std::string> input_names) {
  if (input_names.empty()) throw std::logic_error("PortSwitch: needs at least one input");
  for (auto& name : input_names) DeclareVectorInputPort(std::move(name), size);
  mode_port_ = DeclareVectorInputPort("mode", 1).get_index();
  DeclareVectorOutputPort("y", size, &PortSwitch::CalcOutput, {DependencyTicket::AllInputs()});
}

void PortSwitch::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  const double mode = get_input_port(mode_port_).EvalVector(context)[0];
  const double k = std::round(mode);
  if (!(k >= 0 && k < mode_port_)) {
    throw std::logic_error("PortSwitch '" + get_name() + "': mode " + std::to_string(mode) +
                           " does not select one of its " + std::to_string(mode_port_) + " inputs");
  }
  *y = get_input_port(static_cast<int>(k)).EvalVector(context);
}

}  // namespace caper
