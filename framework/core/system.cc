#include "framework/core/system.h"

#include <sstream>
#include <stdexcept>

namespace caper {

namespace {

template <typename Port>
std::string ListPorts(const std::vector<std::unique_ptr<Port>>& ports) {
  if (ports.empty()) return "none";
  std::string names;
  for (const auto& p : ports) names += (names.empty() ? "'" : ", '") + p->get_name() + "'";
  return names;
}

template <typename Port>
const Port& FindPort(const System& system, const std::vector<std::unique_ptr<Port>>& ports,
                     const std::string& name, const char* direction) {
  for (const auto& p : ports) {
    if (p->get_name() == name) return *p;
  }
  throw std::logic_error("System '" + system.get_name() + "' has no " + direction + " port '" +
                         name + "' (its " + direction + " ports: " + ListPorts(ports) + ")");
}

template <typename Port>
const Port& PortAt(const System& system, const std::vector<std::unique_ptr<Port>>& ports, int index,
                   const char* direction) {
  if (index < 0 || index >= static_cast<int>(ports.size())) {
    throw std::logic_error("System '" + system.get_name() + "' has no " + direction + " port " +
                           std::to_string(index) + " (it has " + std::to_string(ports.size()) +
                           ")");
  }
  return *ports[index];
}

std::string EscapeRecord(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '{' || c == '}' || c == '|' || c == '<' || c == '>' || c == '"') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

const InputPort& System::get_input_port(int index) const {
  return PortAt(*this, inputs_, index, "input");
}
const OutputPort& System::get_output_port(int index) const {
  return PortAt(*this, outputs_, index, "output");
}
const InputPort& System::GetInputPort(const std::string& name) const {
  return FindPort(*this, inputs_, name, "input");
}
const OutputPort& System::GetOutputPort(const std::string& name) const {
  return FindPort(*this, outputs_, name, "output");
}
bool System::HasInputPort(const std::string& name) const {
  for (const auto& p : inputs_) {
    if (p->get_name() == name) return true;
  }
  return false;
}
bool System::HasOutputPort(const std::string& name) const {
  for (const auto& p : outputs_) {
    if (p->get_name() == name) return true;
  }
  return false;
}

InputPort& System::AddInputPort(std::string name, PortDataType type, int size,
                                const std::type_info& value_type) {
  if (HasInputPort(name)) {
    throw std::logic_error("System '" + name_ + "' already has an input port named '" + name + "'");
  }
  inputs_.push_back(std::make_unique<InputPort>(this, num_input_ports(), std::move(name), type,
                                                size, value_type));
  return *inputs_.back();
}

OutputPort& System::AddOutputPort(std::string name, PortDataType type, int size,
                                  const std::type_info& value_type) {
  if (HasOutputPort(name)) {
    throw std::logic_error("System '" + name_ + "' already has an output port named '" + name +
                           "'");
  }
  outputs_.push_back(std::make_unique<OutputPort>(this, num_output_ports(), std::move(name), type,
                                                  size, value_type));
  return *outputs_.back();
}

void System::ValidateContext(const Context& context) const {
  if (&context.get_system() != this) {
    throw std::logic_error("A context of system '" + context.get_system().get_name() +
                           "' was passed to system '" + name_ + "'");
  }
}

const AbstractValue& System::EvalAbstractInput(const Context& context, int port) const {
  ValidateContext(context);
  get_input_port(port);
  return DoEvalInput(context, port);
}

const AbstractValue& System::EvalAbstractOutput(const Context& context, int port) const {
  ValidateContext(context);
  get_output_port(port);
  return DoEvalOutput(context, port);
}

bool System::HasInputValue(const Context& context, int port) const {
  ValidateContext(context);
  get_input_port(port);
  return DoHasInputValue(context, port);
}

FixedInputPortValue& System::FixInputPortValue(Context* context, int port,
                                               const AbstractValue& value) const {
  ValidateContext(*context);
  const InputPort& input = get_input_port(port);
  if (input.is_vector()) {
    if (value.type_info() != typeid(Eigen::VectorXd)) {
      throw std::logic_error("Cannot fix " + input.GetFullDescription() + " (" +
                             input.GetDataDescription() + ") to a value of type " +
                             value.type_name());
    }
    const auto size = value.get_value<Eigen::VectorXd>().size();
    if (size != input.size()) {
      throw std::logic_error("Cannot fix " + input.GetFullDescription() + " (" +
                             input.GetDataDescription() + ") to a vector of size " +
                             std::to_string(size));
    }
  } else if (value.type_info() != input.value_type()) {
    throw std::logic_error("Cannot fix " + input.GetFullDescription() + " (" +
                           input.GetDataDescription() + ") to a value of type " +
                           value.type_name());
  }
  return DoFixInput(context, port, value.Clone());
}

std::string System::GetGraphvizNode(const std::string& node_id) const {
  std::ostringstream out;
  out << node_id << " [shape=record, label=\"{{";
  for (int i = 0; i < num_input_ports(); ++i) {
    out << (i ? "|" : "") << "<u" << i << "> " << EscapeRecord(inputs_[i]->get_name());
  }
  out << "}|" << EscapeRecord(name_) << "|{";
  for (int i = 0; i < num_output_ports(); ++i) {
    out << (i ? "|" : "") << "<y" << i << "> " << EscapeRecord(outputs_[i]->get_name());
  }
  out << "}}\"];\n";
  return out.str();
}

std::string System::GetGraphvizString() const { return DoGetGraphvizString(); }

std::string System::DoGetGraphvizString() const {
  return "digraph {\n  rankdir=LR;\n  " + GetGraphvizNode("s0") + "}\n";
}

}  // namespace caper
