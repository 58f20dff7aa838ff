#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/diagram_context.h"
#include "framework/core/system.h"

namespace caper {

/// A system made of other systems wired output-to-input; built by DiagramBuilder. Its input ports
/// are inputs of subsystems exported by the builder (one diagram input may feed several), its
/// output ports exported subsystem outputs. Diagrams nest: a Diagram can be a subsystem of another.
///
/// Evaluating an output pulls through the wiring; nothing is computed that is not asked for, and
/// each leaf output is cached in its leaf context.
class Diagram final : public System {
 public:
  std::unique_ptr<Context> CreateDefaultContext() const override;
  int num_continuous_states() const override;
  bool HasDirectFeedthrough(int input, int output) const override;

  int num_subsystems() const { return static_cast<int>(systems_.size()); }
  const System& get_subsystem(int index) const { return *systems_.at(index); }
  /// Throws naming the diagram and listing its subsystems if there is no such subsystem.
  const System& GetSubsystemByName(const std::string& name) const;

  /// The context of `subsystem` (a direct or nested subsystem) inside this diagram's `context`.
  /// Throws if `subsystem` is not part of this diagram.
  const Context& GetSubsystemContext(const System& subsystem, const Context& context) const;
  Context& GetMutableSubsystemContext(const System& subsystem, Context* context) const;

  /// The continuous states of every leaf, concatenated in the order of the leaves (depth first).
  Eigen::VectorXd GetContinuousState(const Context& context) const;
  void SetContinuousState(Context* context, const Eigen::Ref<const Eigen::VectorXd>& x) const;
  void CalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const;

  // ---- Framework internals ----
  void ResolveOutput(int port, Context* context, LeafOutputRef* out) const override;
  void ResolveInput(int port, Context* context, std::vector<InputSink>* sinks) const override;
  void CollectLeaves(Context* context, std::vector<LeafInstance>* leaves) const override;

 protected:
  const AbstractValue& DoEvalInput(const Context& context, int port) const override;
  const AbstractValue& DoEvalOutput(const Context& context, int port) const override;
  bool DoHasInputValue(const Context& context, int port) const override;
  FixedInputPortValue& DoFixInput(Context* context, int port,
                                  std::unique_ptr<AbstractValue> value) const override;
  std::string DoGetGraphvizString() const override;

 private:
  friend class DiagramBuilder;
  struct PortRef {
    int system = -1;
    int port = -1;
  };
  struct Connection {
    PortRef output;
    PortRef input;
  };

  explicit Diagram(std::string name) : System(std::move(name)) {}
  // Returns the index path from this diagram down to `subsystem`, or false.
  bool FindPath(const System& subsystem, std::vector<int>* path) const;

  std::vector<std::unique_ptr<System>> systems_;
  std::map<const System*, int> index_of_;
  std::vector<Connection> connections_;
  std::vector<std::vector<PortRef>> exported_inputs_;
  std::vector<PortRef> exported_outputs_;
  std::vector<std::vector<bool>> feedthrough_;  // [diagram input][diagram output]
};

}  // namespace caper
