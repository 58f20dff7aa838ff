#pragma once

#include "framework/core/leaf_system.h"

namespace caper::examples {

/// A sampled PD law on a 1-DoF state with a feedforward term, updated every `period` seconds and
/// held between updates: f_k = ff(t_k) + kp·(r − x(t_k)) − kd·ẋ(t_k).
///
/// Ports: inputs `state` (vector, 2: [x, ẋ]) and `feedforward` (vector, 1); output `force`
/// (vector, 1; the held value, so it depends on the discrete state only).
class DiscretePdController final : public LeafSystem {
 public:
  DiscretePdController(double period, double kp, double kd, double setpoint);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  void CalcForce(const Context& context, Eigen::VectorXd* force) const;
  double kp_, kd_, setpoint_;
};

}  // namespace caper::examples
