#pragma once

#include <Eigen/Core>

#include "framework/core/leaf_system.h"

namespace caper {

/// Outputs a constant vector, held as a numeric parameter (so it can be changed per context).
///
/// Ports: output `y` (vector, size of the value). Depends on the parameter only.
class ConstantVectorSource final : public LeafSystem {
 public:
  explicit ConstantVectorSource(const Eigen::VectorXd& value);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace caper
