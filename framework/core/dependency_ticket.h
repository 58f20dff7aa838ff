#pragma once

#include <vector>

namespace caper {

/// What a computed quantity (an output port, or a system's time derivatives) depends on. A cached
/// value is invalidated exactly when one of its prerequisites changes, so outputs are computed once
/// per relevant change. `AllSources()` (the default) is always correct; narrower sets are faster
/// and tell the diagram which outputs have direct feedthrough from which inputs.
class DependencyTicket {
 public:
  enum class Kind {
    kNothing,
    kTime,
    kContinuousState,
    kDiscreteState,
    kAbstractState,
    kParameters,
    kInput,      // one input port, by index
    kAllInputs,  // every input port
    kAllSources  // everything above
  };

  static DependencyTicket Nothing() { return DependencyTicket(Kind::kNothing); }
  static DependencyTicket Time() { return DependencyTicket(Kind::kTime); }
  static DependencyTicket ContinuousState() { return DependencyTicket(Kind::kContinuousState); }
  static DependencyTicket DiscreteState() { return DependencyTicket(Kind::kDiscreteState); }
  static DependencyTicket AbstractState() { return DependencyTicket(Kind::kAbstractState); }
  static DependencyTicket Parameters() { return DependencyTicket(Kind::kParameters); }
  static DependencyTicket Input(int index) { return DependencyTicket(Kind::kInput, index); }
  static DependencyTicket AllInputs() { return DependencyTicket(Kind::kAllInputs); }
  static DependencyTicket AllSources() { return DependencyTicket(Kind::kAllSources); }

  Kind kind() const { return kind_; }
  int input_index() const { return input_index_; }

 private:
  explicit DependencyTicket(Kind kind, int input_index = -1)
      : kind_(kind), input_index_(input_index) {}
  Kind kind_;
  int input_index_;
};

using Prerequisites = std::vector<DependencyTicket>;

}  // namespace caper
