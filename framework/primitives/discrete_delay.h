#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"

namespace caper {

/// A pure delay of a sampled signal: y(t) = u(t − d) with d = steps · period, for an input that
/// changes only at multiples of `period` (the output of a block updated at that rate, e.g. a
/// 10 kHz controller); y = 0 for t < d. With steps = 0 it passes its input through.
///
/// It reads its input at every tick (from `offset`), before that tick's updates, i.e. the value
/// u held during the last period, and keeps the last `steps` of them: the output after tick n is
/// the read of tick n − steps + 1, so every value comes out exactly d after it went in.
///
/// Ports: input `u` (vector, size), output `y` (vector, size).
/// Throws: std::invalid_argument if size < 1, steps < 0, or the period is not a positive whole
/// number of nanoseconds (from the event declaration).
class DiscreteDelay final : public LeafSystem {
 public:
  DiscreteDelay(int size, double period, int steps, double offset = 0.0);

  int steps() const { return steps_; }
  double delay() const { return steps_ * period_; }

 private:
  void Sample(const Context& context, DiscreteValues* next) const;
  int steps_;
  double period_;
  int size_;
};

}  // namespace caper
