#pragma once

#include "framework/core/leaf_system.h"

namespace caper::examples {

/// A mass on a spring and damper driven by a force: m·ẍ = −k·x − c·ẋ + f.
///
/// State: continuous [x, ẋ]. Parameters: numeric parameter 0 = [m, k, c] (kg, N/m, N·s/m).
/// Ports: input `force` (vector, 1), output `state` (vector, 2: [x, ẋ]; depends on the state only).
/// Throws: std::invalid_argument if m <= 0.
class MassSpringDamper final : public LeafSystem {
 public:
  MassSpringDamper(double mass, double stiffness, double damping);

 private:
  void DoCalcTimeDerivatives(const Context& context,
                             Eigen::Ref<Eigen::VectorXd> derivatives) const override;
  void CalcState(const Context& context, Eigen::VectorXd* state) const;
};

}  // namespace caper::examples
