#include "framework/primitives/discrete_delay.h"

#include <stdexcept>
#include <string>

namespace caper {
namespace {

// Discrete state groups: the output, the ring of the last `steps` reads, the ring's next slot.
constexpr int kOutput = 0;
constexpr int kRing = 1;
constexpr int kNext = 2;

}  // namespace

DiscreteDelay::DiscreteDelay(int size, double period, int steps, double offset)
    : steps_(steps), period_(period), size_(size) {
  set_name("delay");
  if (size < 1 || steps < 0) {
    throw std::invalid_argument("DiscreteDelay: need size >= 1 and steps >= 0, not " +
                                std::to_string(size) + " and " + std::to_string(steps));
  }
  DeclareVectorInputPort("u", size);
  if (steps == 0) {
    DeclareVectorOutputPort(
        "y", size,
        [this](const Context& c, Eigen::VectorXd* y) { *y = get_input_port(0).EvalVector(c); },
        {DependencyTicket::Input(0)});
    return;
  }
  DeclareDiscreteState(size);
  DeclareDiscreteState(size * steps);
  DeclareDiscreteState(1);
  DeclareVectorOutputPort(
      "y", size,
      [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(kOutput); },
      {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, offset, &DiscreteDelay::Sample);
}

void DiscreteDelay::Sample(const Context& context, DiscreteValues* next) const {
  Eigen::VectorXd& ring = (*next)[kRing];
  double& slot = (*next)[kNext][0];
  int k = static_cast<int>(slot);
  ring.segment(k * size_, size_) = get_input_port(0).EvalVector(context);
  k = (k + 1) % steps_;
  slot = k;
  (*next)[kOutput] = ring.segment(k * size_, size_);  // the oldest read
}

}  // namespace caper
