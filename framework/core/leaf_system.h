#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/clock.h"
#include "framework/core/dependency_ticket.h"
#include "framework/core/leaf_context.h"
#include "framework/core/leaf_state.h"
#include "framework/core/system.h"

namespace caper {

/// One event handler of a leaf. Exactly one of the callbacks is set, by `kind`.
struct LeafEvent {
  enum class Kind { kPublish, kDiscreteUpdate, kUnrestrictedUpdate };
  Kind kind = Kind::kPublish;
  /// Reads the context; changes no state.
  std::function<void(const Context&)> publish;
  /// Writes the next discrete state (`next` holds a copy of the current one on entry).
  std::function<void(const Context&, DiscreteValues* next)> discrete_update;
  /// Writes the next continuous, discrete and abstract state of this leaf (a copy on entry).
  std::function<void(const Context&, LeafState* next)> unrestricted_update;
};

/// A periodic event: fires at offset, offset + period, offset + 2·period, ... on the integer
/// nanosecond clock.
struct PeriodicEvent {
  LeafEvent event;
  TimeNs period_ns = 0;
  TimeNs offset_ns = 0;
};

/// A system that computes: it declares its ports, state, parameters and events in its constructor
/// and implements their calculations. Outputs are cached in the context and recomputed only when a
/// declared prerequisite changes (default: any source).
///
/// Ports:  whatever the subclass declares.
/// Throws: std::logic_error when a declaration is invalid (duplicate port name, size < 0, a period
///         that is not a whole number of nanoseconds), naming the system.
class LeafSystem : public System {
 public:
  std::unique_ptr<Context> CreateDefaultContext() const override;
  int num_continuous_states() const override { return static_cast<int>(xc0_.size()); }
  bool HasDirectFeedthrough(int input, int output) const override;

  /// Writes dx/dt into `derivatives` (of size num_continuous_states()).
  void CalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const;

  const std::vector<PeriodicEvent>& periodic_events() const { return periodic_events_; }
  const std::vector<LeafEvent>& initialization_events() const { return initialization_events_; }
  const std::vector<LeafEvent>& per_step_events() const { return per_step_events_; }

  // ---- Framework internals ----
  void ResolveOutput(int port, Context* context, LeafOutputRef* out) const override;
  void ResolveInput(int port, Context* context, std::vector<InputSink>* sinks) const override;
  void CollectLeaves(Context* context, std::vector<LeafInstance>* leaves) const override;
  /// The cached output, computed if stale. `context` must be this system's LeafContext.
  const AbstractValue& EvalOutputFast(const LeafContext& context, int port) const {
    LeafContext::CacheEntry& entry = context.cache_entry(port);
    if (!entry.valid) {
      outputs_calc_[port](context, entry.value.get());
      ++entry.compute_count;
      entry.valid = true;
    }
    return *entry.value;
  }

 protected:
  explicit LeafSystem(std::string name = "");

  // ---- Ports ----
  const InputPort& DeclareVectorInputPort(std::string name, int size);
  template <typename T>
  const InputPort& DeclareAbstractInputPort(std::string name, const T& model_value = T{}) {
    (void)model_value;
    return DeclareInput(std::move(name), PortDataType::kAbstract, -1, typeid(T));
  }

  using VectorCalc = std::function<void(const Context&, Eigen::VectorXd*)>;
  const OutputPort& DeclareVectorOutputPort(std::string name, int size, VectorCalc calc,
                                            Prerequisites prerequisites = {
                                                DependencyTicket::AllSources()});
  template <class S>
  const OutputPort& DeclareVectorOutputPort(std::string name, int size,
                                            void (S::*calc)(const Context&, Eigen::VectorXd*) const,
                                            Prerequisites prerequisites = {
                                                DependencyTicket::AllSources()}) {
    const S* self = static_cast<const S*>(this);
    return DeclareVectorOutputPort(
        std::move(name), size,
        [self, calc](const Context& c, Eigen::VectorXd* y) { (self->*calc)(c, y); },
        std::move(prerequisites));
  }
  template <typename T>
  const OutputPort& DeclareAbstractOutputPort(std::string name, const T& model_value,
                                              std::function<void(const Context&, T*)> calc,
                                              Prerequisites prerequisites = {
                                                  DependencyTicket::AllSources()}) {
    return DeclareOutput(
        std::move(name), PortDataType::kAbstract, -1, typeid(T),
        AbstractValue::Make<T>(model_value),
        [calc = std::move(calc)](const Context& c, AbstractValue* v) {
          calc(c, &v->get_mutable_value<T>());
        },
        std::move(prerequisites));
  }
  template <class S, typename T>
  const OutputPort& DeclareAbstractOutputPort(std::string name, const T& model_value,
                                              void (S::*calc)(const Context&, T*) const,
                                              Prerequisites prerequisites = {
                                                  DependencyTicket::AllSources()}) {
    const S* self = static_cast<const S*>(this);
    return DeclareAbstractOutputPort<T>(
        std::move(name), model_value, [self, calc](const Context& c, T* v) { (self->*calc)(c, v); },
        std::move(prerequisites));
  }

  // ---- State and parameters ----
  void DeclareContinuousState(const Eigen::VectorXd& initial);
  void DeclareContinuousState(int size) { DeclareContinuousState(Eigen::VectorXd::Zero(size)); }
  /// Returns the index of the new discrete state group.
  int DeclareDiscreteState(const Eigen::VectorXd& initial);
  int DeclareDiscreteState(int size) { return DeclareDiscreteState(Eigen::VectorXd::Zero(size)); }
  template <typename T>
  int DeclareAbstractState(const T& initial) {
    abstract_state0_.push_back(AbstractValue::Make<T>(initial));
    return static_cast<int>(abstract_state0_.size()) - 1;
  }
  int DeclareNumericParameter(const Eigen::VectorXd& value);
  template <typename T>
  int DeclareAbstractParameter(const T& value) {
    abstract_parameters0_.push_back(AbstractValue::Make<T>(value));
    return static_cast<int>(abstract_parameters0_.size()) - 1;
  }
  /// Per-context scratch: a workspace of type T that each context of this system owns (a clone
  /// of `model`, made when the context is created), for calculations that need preallocated
  /// buffers (kinematics data, QP matrices). It is not state: nothing reads it across calls, no
  /// cache depends on it, and writing it invalidates nothing. Because every context has its own,
  /// one system can be evaluated in two contexts on two threads at once (Drake's cache entries
  /// serve the same purpose). Returns the index for GetScratch.
  template <typename T>
  int DeclareScratch(const T& model) {
    scratch0_.push_back(AbstractValue::Make<T>(model));
    return static_cast<int>(scratch0_.size()) - 1;
  }
  /// The scratch `index` of `context` (this system's), as a T. Mutable through a const context:
  /// scratch is the calculation's own. Throws std::logic_error naming both types if it is not a T.
  template <typename T>
  T& GetScratch(const Context& context, int index) const {
    return context.as_leaf().scratch(index).get_mutable_value<T>();
  }

  /// What the time derivatives depend on (default: every source). Narrowing this lets the
  /// simulator skip re-initializing a multistep integrator after updates the dynamics cannot see.
  void DeclareTimeDerivativesPrerequisites(Prerequisites prerequisites);

  // ---- Events ----
  void DeclarePeriodicEvent(double period_s, double offset_s, LeafEvent event);
  template <class S>
  void DeclarePeriodicDiscreteUpdateEvent(double period_s, double offset_s,
                                          void (S::*update)(const Context&, DiscreteValues*)
                                              const) {
    DeclarePeriodicEvent(period_s, offset_s, MakeDiscreteUpdate(update));
  }
  template <class S>
  void DeclarePeriodicUnrestrictedUpdateEvent(double period_s, double offset_s,
                                              void (S::*update)(const Context&, LeafState*) const) {
    LeafEvent e;
    e.kind = LeafEvent::Kind::kUnrestrictedUpdate;
    const S* self = static_cast<const S*>(this);
    e.unrestricted_update = [self, update](const Context& c, LeafState* x) {
      (self->*update)(c, x);
    };
    DeclarePeriodicEvent(period_s, offset_s, std::move(e));
  }
  template <class S>
  void DeclarePeriodicPublishEvent(double period_s, double offset_s,
                                   void (S::*publish)(const Context&) const) {
    DeclarePeriodicEvent(period_s, offset_s, MakePublish(publish));
  }
  template <class S>
  void DeclarePerStepPublishEvent(void (S::*publish)(const Context&) const) {
    per_step_events_.push_back(MakePublish(publish));
  }
  void DeclareInitializationEvent(LeafEvent event) {
    initialization_events_.push_back(std::move(event));
  }
  template <class S>
  void DeclareInitializationDiscreteUpdateEvent(void (S::*update)(const Context&, DiscreteValues*)
                                                    const) {
    initialization_events_.push_back(MakeDiscreteUpdate(update));
  }
  template <class S>
  void DeclareInitializationPublishEvent(void (S::*publish)(const Context&) const) {
    initialization_events_.push_back(MakePublish(publish));
  }

  /// The continuous dynamics; the default (no continuous state) writes nothing.
  virtual void DoCalcTimeDerivatives(const Context& context,
                                     Eigen::Ref<Eigen::VectorXd> derivatives) const;

  // ---- Framework overrides ----
  const AbstractValue& DoEvalInput(const Context& context, int port) const override;
  const AbstractValue& DoEvalOutput(const Context& context, int port) const override;
  bool DoHasInputValue(const Context& context, int port) const override;
  FixedInputPortValue& DoFixInput(Context* context, int port,
                                  std::unique_ptr<AbstractValue> value) const override;

 private:
  template <class S>
  LeafEvent MakeDiscreteUpdate(void (S::*update)(const Context&, DiscreteValues*) const) {
    LeafEvent e;
    e.kind = LeafEvent::Kind::kDiscreteUpdate;
    const S* self = static_cast<const S*>(this);
    e.discrete_update = [self, update](const Context& c, DiscreteValues* x) {
      (self->*update)(c, x);
    };
    return e;
  }
  template <class S>
  LeafEvent MakePublish(void (S::*publish)(const Context&) const) {
    LeafEvent e;
    e.kind = LeafEvent::Kind::kPublish;
    const S* self = static_cast<const S*>(this);
    e.publish = [self, publish](const Context& c) { (self->*publish)(c); };
    return e;
  }
  const InputPort& DeclareInput(std::string name, PortDataType type, int size,
                                const std::type_info& value_type);
  using AbstractCalc = std::function<void(const Context&, AbstractValue*)>;
  const OutputPort& DeclareOutput(std::string name, PortDataType type, int size,
                                  const std::type_info& value_type,
                                  std::unique_ptr<AbstractValue> model, AbstractCalc calc,
                                  Prerequisites prerequisites);
  void BuildDependencies() const;

  Eigen::VectorXd xc0_;
  DiscreteValues xd0_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_state0_;
  std::vector<Eigen::VectorXd> numeric_parameters0_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameters0_;
  std::vector<std::unique_ptr<AbstractValue>> scratch0_;
  std::vector<AbstractCalc> outputs_calc_;
  std::vector<std::unique_ptr<AbstractValue>> outputs_model_;
  std::vector<Prerequisites> outputs_prerequisites_;
  Prerequisites derivatives_prerequisites_{DependencyTicket::AllSources()};
  std::vector<PeriodicEvent> periodic_events_;
  std::vector<LeafEvent> initialization_events_;
  std::vector<LeafEvent> per_step_events_;
  // Built at the first CreateDefaultContext, after every declaration (once, even when contexts
  // are created on several threads).
  mutable std::once_flag dependencies_built_;
  mutable std::unique_ptr<LeafDependencies> dependencies_;
};

}  // namespace caper
