#pragma once

// Small leaf systems for the framework's tests.

#include <string>

#include "framework/core/leaf_system.h"

namespace caper::test {

/// y = k·u, direct feedthrough; counts its computations.
class Gain final : public LeafSystem {
 public:
  Gain(int size, double k) : k_(k) {
    DeclareVectorInputPort("u", size);
    DeclareVectorOutputPort(
        "y", size,
        [this](const Context& c, Eigen::VectorXd* y) { *y = k_ * get_input_port(0).EvalVector(c); },
        {DependencyTicket::Input(0)});
  }

 private:
  double k_;
};

/// y = x (discrete state), no feedthrough; x ← x + u at `period`.
class Accumulator final : public LeafSystem {
 public:
  Accumulator(int size, double period) {
    DeclareVectorInputPort("u", size);
    DeclareDiscreteState(size);
    DeclareVectorOutputPort(
        "y", size,
        [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(); },
        {DependencyTicket::DiscreteState()});
    DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &Accumulator::Update);
  }

 private:
  void Update(const Context& c, DiscreteValues* next) const {
    (*next)[0] += get_input_port(0).EvalVector(c);
  }
};

/// An abstract output of type std::string, depending on time.
class StringSource final : public LeafSystem {
 public:
  StringSource() {
    DeclareAbstractOutputPort<std::string>(
        "text", std::string(),
        [](const Context& c, std::string* s) { *s = "t=" + std::to_string(c.get_time()); },
        {DependencyTicket::Time()});
  }
};

/// An abstract input of type std::string and a vector output of its length.
class StringLength final : public LeafSystem {
 public:
  StringLength() {
    DeclareAbstractInputPort<std::string>("text");
    DeclareVectorOutputPort(
        "length", 1,
        [this](const Context& c, Eigen::VectorXd* y) {
          (*y)[0] = static_cast<double>(get_input_port(0).Eval<std::string>(c).size());
        },
        {DependencyTicket::Input(0)});
  }
};

}  // namespace caper::test
