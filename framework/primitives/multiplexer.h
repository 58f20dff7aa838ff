#pragma once

#include <vector>

#include "framework/core/leaf_system.h"

namespace caper {

/// Stacks its inputs into one vector: y = [u0; u1; ...].
///
/// Ports: inputs `u0`, `u1`, ... (vector, sizes as given), output `y` (vector, their sum).
/// Direct feedthrough from every input.
class Multiplexer final : public LeafSystem {
 public:
  explicit Multiplexer(std::vector<int> input_sizes);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  std::vector<int> sizes_;
};

}  // namespace caper
