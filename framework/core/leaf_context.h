#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "framework/core/abstract_value.h"
#include "framework/core/context.h"
#include "framework/core/dependency_ticket.h"
#include "framework/core/fixed_input_port_value.h"

namespace caper {

class LeafSystem;

/// The discrete state of a leaf: numbered groups of numeric vectors.
using DiscreteValues = std::vector<Eigen::VectorXd>;

/// Which cached entries of a leaf depend on which sources, computed once per LeafSystem from its
/// declarations and shared by all its contexts. Entry i < num_outputs is output port i; the last
/// entry stands for the time derivatives (it has no value: the simulator uses its validity to know
/// whether a discrete update changed what the continuous dynamics see).
struct LeafDependencies {
  static constexpr int kNumSourceKinds = 5;  // time, xc, xd, xa, parameters
  std::array<std::vector<int>, kNumSourceKinds> entries_by_source;
  std::vector<std::vector<int>> entries_by_input;
  int num_entries = 0;
};

/// The Context of a LeafSystem. Getting a mutable reference to anything invalidates the cached
/// values that depend on it, here and downstream, at the moment of the call.
class LeafContext final : public Context {
 public:
  /// Built by LeafSystem::CreateDefaultContext.
  LeafContext(const LeafSystem* system, const LeafDependencies* dependencies);

  bool is_diagram_context() const override { return false; }
  void SetTime(double time) override;
  int num_continuous_states() const override { return static_cast<int>(xc_.size()); }

  // Continuous state.
  const Eigen::VectorXd& get_continuous_state() const { return xc_; }
  Eigen::VectorXd& get_mutable_continuous_state();
  void SetContinuousState(const Eigen::Ref<const Eigen::VectorXd>& xc);

  // Discrete state groups.
  int num_discrete_state_groups() const { return static_cast<int>(xd_.size()); }
  const Eigen::VectorXd& get_discrete_state(int group = 0) const;
  Eigen::VectorXd& get_mutable_discrete_state(int group = 0);
  const DiscreteValues& get_discrete_values() const { return xd_; }
  /// Swaps in a whole set of discrete values (same sizes), invalidating once.
  void SwapDiscreteValues(DiscreteValues* values);

  // Abstract state.
  int num_abstract_states() const { return static_cast<int>(xa_.size()); }
  const AbstractValue& get_abstract_state(int index) const;
  AbstractValue& get_mutable_abstract_state(int index);
  template <typename T>
  const T& get_abstract_state(int index) const {
    return get_abstract_state(index).get_value<T>();
  }
  template <typename T>
  T& get_mutable_abstract_state(int index) {
    return get_mutable_abstract_state(index).get_mutable_value<T>();
  }

  // Parameters.
  int num_numeric_parameters() const { return static_cast<int>(numeric_parameters_.size()); }
  const Eigen::VectorXd& get_numeric_parameter(int index) const;
  Eigen::VectorXd& get_mutable_numeric_parameter(int index);
  const AbstractValue& get_abstract_parameter(int index) const;
  AbstractValue& get_mutable_abstract_parameter(int index);
  template <typename T>
  const T& get_abstract_parameter(int index) const {
    return get_abstract_parameter(index).get_value<T>();
  }
  template <typename T>
  T& get_mutable_abstract_parameter(int index) {
    return get_mutable_abstract_parameter(index).get_mutable_value<T>();
  }

  /// The system's per-context scratch `index` (LeafSystem::DeclareScratch): mutable through a
  /// const context, invalidating nothing. Throws std::out_of_range for a bad index.
  AbstractValue& scratch(int index) const;

  /// How many times output port `port` has been computed in this context (for tests and profiling).
  int64_t output_compute_count(int port) const { return entries_[port].compute_count; }

  // ---- Used by LeafSystem, Diagram and Simulator; not by block authors. ----
  struct CacheEntry {
    std::unique_ptr<AbstractValue> value;
    bool valid = false;
    int64_t compute_count = 0;
    std::vector<InputSink> subscribers;
  };
  struct InputSource {
    const LeafSystem* system = nullptr;  // upstream leaf, when connected
    LeafContext* context = nullptr;
    int port = -1;
    FixedInputPortValue* fixed = nullptr;  // when fixed
  };
  CacheEntry& cache_entry(int index) const { return entries_[index]; }
  int derivatives_entry() const { return dependencies_->num_entries - 1; }
  const InputSource& input_source(int port) const { return inputs_[port]; }
  void ConnectInput(int port, const LeafSystem* system, LeafContext* context, int output_port);
  void ConnectInputToFixedValue(int port, FixedInputPortValue* fixed);
  /// Owns a value fixed on one of this leaf's own inputs.
  FixedInputPortValue& AdoptFixedValue(int port, std::unique_ptr<AbstractValue> value);
  void InvalidateInput(int port);
  void InvalidateEntry(int index);

  // Allocation, used by LeafSystem::CreateDefaultContext.
  void InitializeStorage(Eigen::VectorXd xc, DiscreteValues xd,
                         std::vector<std::unique_ptr<AbstractValue>> xa,
                         std::vector<Eigen::VectorXd> numeric_parameters,
                         std::vector<std::unique_ptr<AbstractValue>> abstract_parameters,
                         std::vector<std::unique_ptr<AbstractValue>> output_values, int num_inputs);
  void InitializeScratch(std::vector<std::unique_ptr<AbstractValue>> scratch);

 private:
  enum Source { kTime = 0, kContinuousState, kDiscreteState, kAbstractState, kParameters };
  void InvalidateSource(Source source);
  const LeafDependencies* dependencies_;
  Eigen::VectorXd xc_;
  DiscreteValues xd_;
  std::vector<std::unique_ptr<AbstractValue>> xa_;
  std::vector<Eigen::VectorXd> numeric_parameters_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameters_;
  mutable std::vector<CacheEntry> entries_;
  std::vector<std::unique_ptr<AbstractValue>> scratch_;  // the values are mutable: see scratch()
  std::vector<InputSource> inputs_;
  std::vector<std::unique_ptr<FixedInputPortValue>> owned_fixed_values_;
};

}  // namespace caper
