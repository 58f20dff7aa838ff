#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/abstract_value.h"
#include "framework/core/context.h"
#include "framework/core/fixed_input_port_value.h"
#include "framework/core/input_port.h"
#include "framework/core/output_port.h"

namespace caper {

class LeafSystem;
class LeafContext;

/// The base of every block: a name, typed input and output ports, and a way to make a Context.
/// Systems are const while they run; everything that varies lives in the Context. A System is a
/// LeafSystem (which computes) or a Diagram (which wires other systems).
///
/// Errors name the system and the port: asking for a port that does not exist, evaluating an input
/// that is neither connected nor fixed, or passing a context of another system throws
/// std::logic_error.
class System {
 public:
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& get_name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  int num_input_ports() const { return static_cast<int>(inputs_.size()); }
  int num_output_ports() const { return static_cast<int>(outputs_.size()); }
  const InputPort& get_input_port(int index) const;
  const OutputPort& get_output_port(int index) const;
  /// By name; throws naming the system and listing its ports when there is no such port.
  const InputPort& GetInputPort(const std::string& name) const;
  const OutputPort& GetOutputPort(const std::string& name) const;
  bool HasInputPort(const std::string& name) const;
  bool HasOutputPort(const std::string& name) const;

  virtual std::unique_ptr<Context> CreateDefaultContext() const = 0;
  virtual int num_continuous_states() const = 0;
  /// True if output `output` can change when input `input` changes with nothing else changing.
  virtual bool HasDirectFeedthrough(int input, int output) const = 0;

  const AbstractValue& EvalAbstractInput(const Context& context, int port) const;
  const AbstractValue& EvalAbstractOutput(const Context& context, int port) const;
  bool HasInputValue(const Context& context, int port) const;
  /// Fixes input `port` in `context` to a copy of `value`. Throws on a size or type mismatch, or if
  /// the input is connected inside a diagram.
  FixedInputPortValue& FixInputPortValue(Context* context, int port,
                                         const AbstractValue& value) const;

  /// This system as a GraphViz dot graph (a diagram shows its subsystems and their wiring).
  std::string GetGraphvizString() const;

  /// Throws std::logic_error if `context` was not created by this system.
  void ValidateContext(const Context& context) const;

  // ---- Framework internals (used by Diagram and Simulator) ----
  struct LeafOutputRef {
    const LeafSystem* system = nullptr;
    LeafContext* context = nullptr;
    int port = -1;
  };
  struct LeafInstance {
    const LeafSystem* system = nullptr;
    LeafContext* context = nullptr;
  };
  virtual void ResolveOutput(int port, Context* context, LeafOutputRef* out) const = 0;
  virtual void ResolveInput(int port, Context* context, std::vector<InputSink>* sinks) const = 0;
  virtual void CollectLeaves(Context* context, std::vector<LeafInstance>* leaves) const = 0;
  /// The dot statements that draw this system as one node named `node_id`, with one record field
  /// per port (`u<i>` and `y<i>`).
  std::string GetGraphvizNode(const std::string& node_id) const;

 protected:
  explicit System(std::string name) : name_(std::move(name)) {}

  InputPort& AddInputPort(std::string name, PortDataType type, int size,
                          const std::type_info& value_type);
  OutputPort& AddOutputPort(std::string name, PortDataType type, int size,
                            const std::type_info& value_type);

  virtual const AbstractValue& DoEvalInput(const Context& context, int port) const = 0;
  virtual const AbstractValue& DoEvalOutput(const Context& context, int port) const = 0;
  virtual bool DoHasInputValue(const Context& context, int port) const = 0;
  virtual FixedInputPortValue& DoFixInput(Context* context, int port,
                                          std::unique_ptr<AbstractValue> value) const = 0;
  virtual std::string DoGetGraphvizString() const;

 private:
  std::string name_;
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
};

}  // namespace caper
