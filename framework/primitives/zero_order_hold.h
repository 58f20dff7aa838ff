#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"

namespace caper {

/// Samples its input every `period` seconds (from `offset`) and holds it: y(t) = u(t_k) for
/// t_k <= t < t_k+1. The output depends on the held state only, so a hold breaks algebraic loops.
///
/// Ports: input `u` (vector, size), output `y` (vector, size).
/// Throws: std::invalid_argument if the period is not a positive whole number of nanoseconds.
class ZeroOrderHold final : public LeafSystem {
 public:
  ZeroOrderHold(double period, int size, double offset = 0.0);
  ZeroOrderHold(double period, const Eigen::VectorXd& initial_output, double offset = 0.0);

 private:
  void Sample(const Context& context, DiscreteValues* next) const;
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace caper
