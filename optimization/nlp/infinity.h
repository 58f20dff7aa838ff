#pragma once

#include <limits>

namespace caper::opt {

/// The bound of an unbounded side of a variable or constraint (the solvers map it to their own).
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace caper::opt
