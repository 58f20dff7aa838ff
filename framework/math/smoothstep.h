#pragma once

#include <algorithm>

namespace caper::math {

/// The cubic smoothstep 3u² − 2u³ of u clamped to [0, 1]: 0 to 1 with zero slope at both ends.
inline double Smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace caper::math
