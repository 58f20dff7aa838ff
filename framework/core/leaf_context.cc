#include "framework/core/leaf_context.h"

#include <stdexcept>
#include <string>

#include "framework/core/leaf_system.h"

namespace caper {

LeafContext::LeafContext(const LeafSystem* system, const LeafDependencies* dependencies)
    : Context(system), dependencies_(dependencies) {}

void LeafContext::InitializeScratch(std::vector<std::unique_ptr<AbstractValue>> scratch) {
  scratch_ = std::move(scratch);
}

AbstractValue& LeafContext::scratch(int index) const {
  if (index < 0 || index >= static_cast<int>(scratch_.size())) {
    throw std::out_of_range("System '" + get_system().get_name() + "': no scratch " +
                            std::to_string(index) + " (it declares " +
                            std::to_string(scratch_.size()) + ")");
  }
  return *scratch_[index];
}

void LeafContext::InitializeStorage(Eigen::VectorXd xc, DiscreteValues xd,
                                    std::vector<std::unique_ptr<AbstractValue>> xa,
                                    std::vector<Eigen::VectorXd> numeric_parameters,
                                    std::vector<std::unique_ptr<AbstractValue>> abstract_parameters,
                                    std::vector<std::unique_ptr<AbstractValue>> output_values,
                                    int num_inputs) {
  xc_ = std::move(xc);
  xd_ = std::move(xd);
  xa_ = std::move(xa);
  numeric_parameters_ = std::move(numeric_parameters);
  abstract_parameters_ = std::move(abstract_parameters);
  entries_.resize(dependencies_->num_entries);
  for (size_t i = 0; i < output_values.size(); ++i) entries_[i].value = std::move(output_values[i]);
  inputs_.resize(num_inputs);
}

namespace {
[[noreturn]] void ThrowIndex(const System& system, const char* what, int index, int count) {
  throw std::out_of_range("System '" + system.get_name() + "': " + what + " " +
                          std::to_string(index) + " does not exist (it has " +
                          std::to_string(count) + ")");
}
}  // namespace

void LeafContext::SetTime(double time) {
  if (time == time_) return;
  time_ = time;
  InvalidateSource(kTime);
}

Eigen::VectorXd& LeafContext::get_mutable_continuous_state() {
  InvalidateSource(kContinuousState);
  return xc_;
}

void LeafContext::SetContinuousState(const Eigen::Ref<const Eigen::VectorXd>& xc) {
  if (xc.size() != xc_.size()) {
    throw std::invalid_argument("System '" + get_system().get_name() +
                                "': continuous state has size " + std::to_string(xc_.size()) +
                                ", not " + std::to_string(xc.size()));
  }
  InvalidateSource(kContinuousState);
  xc_ = xc;
}

const Eigen::VectorXd& LeafContext::get_discrete_state(int group) const {
  if (group < 0 || group >= num_discrete_state_groups()) {
    ThrowIndex(get_system(), "discrete state group", group, num_discrete_state_groups());
  }
  return xd_[group];
}

Eigen::VectorXd& LeafContext::get_mutable_discrete_state(int group) {
  if (group < 0 || group >= num_discrete_state_groups()) {
    ThrowIndex(get_system(), "discrete state group", group, num_discrete_state_groups());
  }
  InvalidateSource(kDiscreteState);
  return xd_[group];
}

void LeafContext::SwapDiscreteValues(DiscreteValues* values) {
  InvalidateSource(kDiscreteState);
  xd_.swap(*values);
}

const AbstractValue& LeafContext::get_abstract_state(int index) const {
  if (index < 0 || index >= num_abstract_states()) {
    ThrowIndex(get_system(), "abstract state", index, num_abstract_states());
  }
  return *xa_[index];
}

AbstractValue& LeafContext::get_mutable_abstract_state(int index) {
  if (index < 0 || index >= num_abstract_states()) {
    ThrowIndex(get_system(), "abstract state", index, num_abstract_states());
  }
  InvalidateSource(kAbstractState);
  return *xa_[index];
}

const Eigen::VectorXd& LeafContext::get_numeric_parameter(int index) const {
  if (index < 0 || index >= num_numeric_parameters()) {
    ThrowIndex(get_system(), "numeric parameter", index, num_numeric_parameters());
  }
  return numeric_parameters_[index];
}

Eigen::VectorXd& LeafContext::get_mutable_numeric_parameter(int index) {
  if (index < 0 || index >= num_numeric_parameters()) {
    ThrowIndex(get_system(), "numeric parameter", index, num_numeric_parameters());
  }
  InvalidateSource(kParameters);
  return numeric_parameters_[index];
}

const AbstractValue& LeafContext::get_abstract_parameter(int index) const {
  const int count = static_cast<int>(abstract_parameters_.size());
  if (index < 0 || index >= count) ThrowIndex(get_system(), "abstract parameter", index, count);
  return *abstract_parameters_[index];
}

AbstractValue& LeafContext::get_mutable_abstract_parameter(int index) {
  const int count = static_cast<int>(abstract_parameters_.size());
  if (index < 0 || index >= count) ThrowIndex(get_system(), "abstract parameter", index, count);
  InvalidateSource(kParameters);
  return *abstract_parameters_[index];
}

void LeafContext::ConnectInput(int port, const LeafSystem* system, LeafContext* context,
                               int output_port) {
  inputs_[port] = InputSource{system, context, output_port, nullptr};
  context->entries_[output_port].subscribers.push_back(InputSink{this, port});
  InvalidateInput(port);
}

void LeafContext::ConnectInputToFixedValue(int port, FixedInputPortValue* fixed) {
  inputs_[port] = InputSource{nullptr, nullptr, -1, fixed};
  fixed->AddSubscriber(InputSink{this, port});
  InvalidateInput(port);
}

FixedInputPortValue& LeafContext::AdoptFixedValue(int port, std::unique_ptr<AbstractValue> value) {
  owned_fixed_values_.push_back(std::make_unique<FixedInputPortValue>(std::move(value)));
  ConnectInputToFixedValue(port, owned_fixed_values_.back().get());
  return *owned_fixed_values_.back();
}

// Invariant: a valid entry has only valid prerequisites, so an entry already invalid has nothing
// valid downstream and the walk stops there.
void LeafContext::InvalidateEntry(int index) {
  CacheEntry& entry = entries_[index];
  if (!entry.valid) return;
  entry.valid = false;
  for (const InputSink& sink : entry.subscribers) sink.context->InvalidateInput(sink.port);
}

void LeafContext::InvalidateInput(int port) {
  for (int index : dependencies_->entries_by_input[port]) InvalidateEntry(index);
}

void LeafContext::InvalidateSource(Source source) {
  for (int index : dependencies_->entries_by_source[source]) InvalidateEntry(index);
}

}  // namespace caper
