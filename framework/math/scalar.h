#pragma once

// Scalar helpers shared by the templated math: code that must work for `double` and for Eigen's
// forward-mode AutoDiff (`Eigen::AutoDiffScalar<Der>`, nested or not) branches on the *value* of a
// scalar, never on the scalar itself, so that each branch is a smooth formula whose derivatives are
// exact up to the branch point.

#include <type_traits>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace caper::math {

/// The value of a plain arithmetic scalar: the scalar itself.
template <typename T>
requires std::is_arithmetic_v<T>
constexpr T ScalarValue(T x) { return x; }

/// The value of an AutoDiff scalar with its derivatives dropped; recurses through nested AutoDiff.
template <typename Der>
auto ScalarValue(const Eigen::AutoDiffScalar<Der>& x) {
  return ScalarValue(x.value());
}

}  // namespace caper::math
