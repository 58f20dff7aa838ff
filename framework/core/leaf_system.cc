#include "framework/core/leaf_system.h"

#include <stdexcept>

namespace caper {

LeafSystem::LeafSystem(std::string name) : System(std::move(name)) {}

const InputPort& LeafSystem::DeclareVectorInputPort(std::string name, int size) {
  if (size < 0) {
    throw std::logic_error("System '" + get_name() + "': input port '" + name +
                           "' cannot have negative size " + std::to_string(size));
  }
  return DeclareInput(std::move(name), PortDataType::kVector, size, typeid(Eigen::VectorXd));
}

const InputPort& LeafSystem::DeclareInput(std::string name, PortDataType type, int size,
                                          const std::type_info& value_type) {
  return AddInputPort(std::move(name), type, size, value_type);
}

const OutputPort& LeafSystem::DeclareVectorOutputPort(std::string name, int size, VectorCalc calc,
                                                      Prerequisites prerequisites) {
  if (size < 0) {
    throw std::logic_error("System '" + get_name() + "': output port '" + name +
                           "' cannot have negative size " + std::to_string(size));
  }
  return DeclareOutput(
      std::move(name), PortDataType::kVector, size, typeid(Eigen::VectorXd),
      AbstractValue::Make<Eigen::VectorXd>(Eigen::VectorXd::Zero(size)),
      [calc = std::move(calc)](const Context& c, AbstractValue* v) {
        calc(c, &v->get_mutable_value<Eigen::VectorXd>());
      },
      std::move(prerequisites));
}

const OutputPort& LeafSystem::DeclareOutput(std::string name, PortDataType type, int size,
                                            const std::type_info& value_type,
                                            std::unique_ptr<AbstractValue> model, AbstractCalc calc,
                                            Prerequisites prerequisites) {
  const OutputPort& port = AddOutputPort(std::move(name), type, size, value_type);
  outputs_calc_.push_back(std::move(calc));
  outputs_model_.push_back(std::move(model));
  outputs_prerequisites_.push_back(std::move(prerequisites));
  return port;
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& initial) { xc0_ = initial; }

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& initial) {
  xd0_.push_back(initial);
  return static_cast<int>(xd0_.size()) - 1;
}

int LeafSystem::DeclareNumericParameter(const Eigen::VectorXd& value) {
  numeric_parameters0_.push_back(value);
  return static_cast<int>(numeric_parameters0_.size()) - 1;
}

void LeafSystem::DeclareTimeDerivativesPrerequisites(Prerequisites prerequisites) {
  derivatives_prerequisites_ = std::move(prerequisites);
}

void LeafSystem::DeclarePeriodicEvent(double period_s, double offset_s, LeafEvent event) {
  const std::string what = "System '" + get_name() + "': periodic event";
  PeriodicEvent periodic{std::move(event), SecondsToNanoseconds(period_s, what + " period"),
                         SecondsToNanoseconds(offset_s, what + " offset")};
  if (periodic.period_ns <= 0) {
    throw std::logic_error(what + " period must be positive, not " + std::to_string(period_s));
  }
  periodic_events_.push_back(std::move(periodic));
}

void LeafSystem::DoCalcTimeDerivatives(const Context&, Eigen::Ref<Eigen::VectorXd>) const {}

void LeafSystem::CalcTimeDerivatives(const Context& context,
                                     Eigen::Ref<Eigen::VectorXd> derivatives) const {
  ValidateContext(context);
  if (derivatives.size() != num_continuous_states()) {
    throw std::logic_error("System '" + get_name() + "': derivatives have size " +
                           std::to_string(derivatives.size()) + " but the continuous state has " +
                           std::to_string(num_continuous_states()));
  }
  DoCalcTimeDerivatives(context, derivatives);
}

namespace {
bool DependsOnInput(const Prerequisites& prerequisites, int input) {
  for (const DependencyTicket& t : prerequisites) {
    switch (t.kind()) {
      case DependencyTicket::Kind::kAllSources:
      case DependencyTicket::Kind::kAllInputs:
        return true;
      case DependencyTicket::Kind::kInput:
        if (t.input_index() == input) return true;
        break;
      default:
        break;
    }
  }
  return false;
}

bool DependsOnSource(const Prerequisites& prerequisites, DependencyTicket::Kind source) {
  for (const DependencyTicket& t : prerequisites) {
    if (t.kind() == DependencyTicket::Kind::kAllSources || t.kind() == source) return true;
  }
  return false;
}
}  // namespace

bool LeafSystem::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  get_output_port(output);
  return DependsOnInput(outputs_prerequisites_[output], input);
}

void LeafSystem::BuildDependencies() const {
  auto deps = std::make_unique<LeafDependencies>();
  const int num_outputs = num_output_ports();
  deps->num_entries = num_outputs + 1;  // + the time derivatives
  deps->entries_by_input.resize(num_input_ports());
  static constexpr DependencyTicket::Kind kSources[LeafDependencies::kNumSourceKinds] = {
      DependencyTicket::Kind::kTime, DependencyTicket::Kind::kContinuousState,
      DependencyTicket::Kind::kDiscreteState, DependencyTicket::Kind::kAbstractState,
      DependencyTicket::Kind::kParameters};
  for (int entry = 0; entry < deps->num_entries; ++entry) {
    const Prerequisites& prerequisites =
        entry < num_outputs ? outputs_prerequisites_[entry] : derivatives_prerequisites_;
    for (const DependencyTicket& t : prerequisites) {
      if (t.kind() == DependencyTicket::Kind::kInput &&
          (t.input_index() < 0 || t.input_index() >= num_input_ports())) {
        throw std::logic_error("System '" + get_name() + "': a prerequisite names input port " +
                               std::to_string(t.input_index()) + ", which does not exist");
      }
    }
    for (int s = 0; s < LeafDependencies::kNumSourceKinds; ++s) {
      if (DependsOnSource(prerequisites, kSources[s])) deps->entries_by_source[s].push_back(entry);
    }
    for (int i = 0; i < num_input_ports(); ++i) {
      if (DependsOnInput(prerequisites, i)) deps->entries_by_input[i].push_back(entry);
    }
  }
  dependencies_ = std::move(deps);
}

std::unique_ptr<Context> LeafSystem::CreateDefaultContext() const {
  std::call_once(dependencies_built_, [this] { BuildDependencies(); });
  auto context = std::make_unique<LeafContext>(this, dependencies_.get());
  std::vector<std::unique_ptr<AbstractValue>> xa, abstract_parameters, outputs, scratch;
  for (const auto& v : abstract_state0_) xa.push_back(v->Clone());
  for (const auto& v : abstract_parameters0_) abstract_parameters.push_back(v->Clone());
  for (const auto& v : outputs_model_) outputs.push_back(v->Clone());
  for (const auto& v : scratch0_) scratch.push_back(v->Clone());
  context->InitializeStorage(xc0_, xd0_, std::move(xa), numeric_parameters0_,
                             std::move(abstract_parameters), std::move(outputs), num_input_ports());
  context->InitializeScratch(std::move(scratch));
  return context;
}

const AbstractValue& LeafSystem::DoEvalInput(const Context& context, int port) const {
  const LeafContext::InputSource& source =
      static_cast<const LeafContext&>(context).input_source(port);
  if (source.fixed != nullptr) return source.fixed->get_value();
  if (source.system != nullptr) return source.system->EvalOutputFast(*source.context, source.port);
  throw std::logic_error(get_input_port(port).GetFullDescription() +
                         " is neither connected nor fixed");
}

const AbstractValue& LeafSystem::DoEvalOutput(const Context& context, int port) const {
  return EvalOutputFast(static_cast<const LeafContext&>(context), port);
}

bool LeafSystem::DoHasInputValue(const Context& context, int port) const {
  const LeafContext::InputSource& source =
      static_cast<const LeafContext&>(context).input_source(port);
  return source.fixed != nullptr || source.system != nullptr;
}

FixedInputPortValue& LeafSystem::DoFixInput(Context* context, int port,
                                            std::unique_ptr<AbstractValue> value) const {
  LeafContext& leaf = context->as_leaf();
  const LeafContext::InputSource& source = leaf.input_source(port);
  if (source.system != nullptr) {
    throw std::logic_error("Cannot fix " + get_input_port(port).GetFullDescription() +
                           ": it is connected to " +
                           source.system->get_output_port(source.port).GetFullDescription());
  }
  if (source.fixed != nullptr) {
    source.fixed->GetMutableAbstractValue().SetFrom(*value);
    return *source.fixed;
  }
  return leaf.AdoptFixedValue(port, std::move(value));
}

void LeafSystem::ResolveOutput(int port, Context* context, LeafOutputRef* out) const {
  *out = LeafOutputRef{this, &context->as_leaf(), port};
}

void LeafSystem::ResolveInput(int port, Context* context, std::vector<InputSink>* sinks) const {
  sinks->push_back(InputSink{&context->as_leaf(), port});
}

void LeafSystem::CollectLeaves(Context* context, std::vector<LeafInstance>* leaves) const {
  leaves->push_back(LeafInstance{this, &context->as_leaf()});
}

}  // namespace caper
