#include "framework/core/clock.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace caper {

TimeNs SecondsToNanoseconds(double seconds, std::string_view what) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 9.2e9) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(seconds) +
                                " s is not a time in [0, 9.2e9] s");
  }
  const double ns = seconds * 1e9;
  const double rounded = std::round(ns);
  if (std::abs(ns - rounded) > 1e-3) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(seconds) +
                                " s is not a whole number of nanoseconds");
  }
  return static_cast<TimeNs>(rounded);
}

}  // namespace caper
