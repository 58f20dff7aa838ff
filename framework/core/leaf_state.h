#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "framework/core/abstract_value.h"

namespace caper {

/// The whole state of one leaf, as an unrestricted update reads and writes it.
struct LeafState {
  Eigen::VectorXd continuous;
  std::vector<Eigen::VectorXd> discrete;
  std::vector<std::unique_ptr<AbstractValue>> abstract;
};

}  // namespace caper
