#include "framework/math/breakpoints.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace caper::math {
namespace {

std::string Format(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

}  // namespace

Breakpoints::Breakpoints(std::vector<double> times, std::string_view owner)
    : times_(std::move(times)) {
  const std::string prefix = std::string(owner) + ": ";
  if (times_.size() < 2) {
    throw std::invalid_argument(prefix + "need at least 2 breakpoints, got " +
                                std::to_string(times_.size()));
  }
  for (std::size_t i = 0; i < times_.size(); ++i) {
    if (!std::isfinite(times_[i])) {
      throw std::invalid_argument(prefix + "breakpoint t[" + std::to_string(i) + "] is not finite");
    }
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw std::invalid_argument(prefix + "breakpoints must be strictly increasing, but t[" +
                                  std::to_string(i) + "] = " + Format(times_[i]) +
                                  " is not greater than t[" + std::to_string(i - 1) +
                                  "] = " + Format(times_[i - 1]));
    }
  }
  const int n = num_segments();
  const double step = (end_time() - start_time()) / n;
  uniform_ = true;
  for (int i = 1; i < n; ++i) {
    if (std::abs(times_[i] - (start_time() + i * step)) > 1e-6 * step) {
      uniform_ = false;
      break;
    }
  }
  inverse_step_ = 1.0 / step;
}

int Breakpoints::SegmentIndex(double t) const {
  const int last = num_segments() - 1;
  if (!(t > times_.front())) return 0;  // also NaN
  if (t >= times_.back()) return last;
  if (uniform_) {
    int i = std::clamp(static_cast<int>((t - times_.front()) * inverse_step_), 0, last);
    // The guess is off by at most one step where i * step and t_i differ by round-off.
    while (i > 0 && t < times_[i]) --i;
    while (i < last && t >= times_[i + 1]) ++i;
    return i;
  }
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  return std::clamp(static_cast<int>(upper - times_.begin()) - 1, 0, last);
}

double Breakpoints::Clamp(double t) const { return std::clamp(t, times_.front(), times_.back()); }

}  // namespace caper::math
