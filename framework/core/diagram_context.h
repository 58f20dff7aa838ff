#pragma once

#include <memory>
#include <vector>

#include "framework/core/context.h"
#include "framework/core/fixed_input_port_value.h"

namespace caper {

class Diagram;

/// The Context of a Diagram: one subcontext per subsystem, in the order the subsystems were added.
/// Use Diagram::GetSubsystemContext to find the one of a given subsystem.
class DiagramContext final : public Context {
 public:
  DiagramContext(const Diagram* diagram, std::vector<std::unique_ptr<Context>> children);

  bool is_diagram_context() const override { return true; }
  void SetTime(double time) override;
  int num_continuous_states() const override { return num_continuous_states_; }

  int num_subcontexts() const { return static_cast<int>(children_.size()); }
  const Context& subcontext(int i) const { return *children_[i]; }
  Context& mutable_subcontext(int i) { return *children_[i]; }

  /// Owns a value fixed on one of the diagram's exported inputs.
  FixedInputPortValue& AdoptFixedValue(int port, std::unique_ptr<AbstractValue> value);
  const FixedInputPortValue* fixed_input(int port) const;

 private:
  std::vector<std::unique_ptr<Context>> children_;
  std::vector<std::unique_ptr<FixedInputPortValue>> fixed_inputs_;
  int num_continuous_states_ = 0;
};

}  // namespace caper
