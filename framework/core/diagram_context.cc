#include "framework/core/diagram_context.h"

#include "framework/core/diagram.h"

namespace caper {

DiagramContext::DiagramContext(const Diagram* diagram,
                               std::vector<std::unique_ptr<Context>> children)
    : Context(diagram), children_(std::move(children)) {
  fixed_inputs_.resize(diagram->num_input_ports());
  for (const auto& child : children_) num_continuous_states_ += child->num_continuous_states();
}

void DiagramContext::SetTime(double time) {
  time_ = time;
  for (auto& child : children_) child->SetTime(time);
}

FixedInputPortValue& DiagramContext::AdoptFixedValue(int port,
                                                     std::unique_ptr<AbstractValue> value) {
  fixed_inputs_[port] = std::make_unique<FixedInputPortValue>(std::move(value));
  return *fixed_inputs_[port];
}

const FixedInputPortValue* DiagramContext::fixed_input(int port) const {
  return fixed_inputs_[port].get();
}

}  // namespace caper
