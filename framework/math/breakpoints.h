#pragma once

// The time grid t_0 < t_1 < ... < t_n of a piecewise trajectory, and the lookup of the segment
// that contains a time.

#include <string_view>
#include <vector>

namespace caper::math {

/// Strictly increasing breakpoints t_0 < ... < t_n (n >= 1 segments; times in seconds).
///
/// SegmentIndex(t) is O(1) when the breakpoints are uniformly spaced (detected at construction, to
/// a relative tolerance of 1e-6 of the step; the guess is then corrected against the stored times,
/// so the answer is exact either way) and a binary search otherwise. The class holds no mutable
/// state, so lookups are thread-safe and never allocate.
class Breakpoints {
 public:
  /// Throws std::invalid_argument, with messages prefixed by `owner` (the class using the grid):
  /// "<owner>: need at least 2 breakpoints, got N",
  /// "<owner>: breakpoint t[i] is not finite",
  /// "<owner>: breakpoints must be strictly increasing, but t[i] = a is not greater than
  ///  t[i-1] = b".
  explicit Breakpoints(std::vector<double> times, std::string_view owner = "Breakpoints");

  /// Number of breakpoints, n + 1.
  int size() const { return static_cast<int>(times_.size()); }
  /// Number of segments, n.
  int num_segments() const { return size() - 1; }
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }
  /// t_i; no bounds check.
  double time(int i) const { return times_[i]; }
  /// t_{i+1} - t_i; no bounds check.
  double duration(int i) const { return times_[i + 1] - times_[i]; }
  const std::vector<double>& times() const { return times_; }
  bool is_uniform() const { return uniform_; }

  /// The segment i with t_i <= t < t_{i+1}; the last segment for t >= t_n and the first for
  /// t < t_0 (or NaN). Exactly at an interior breakpoint t_i this is segment i, the one that starts
  /// there.
  int SegmentIndex(double t) const;

  /// t clamped to [t_0, t_n].
  double Clamp(double t) const;

 private:
  std::vector<double> times_;
  bool uniform_ = false;
  double inverse_step_ = 0.0;
};

}  // namespace caper::math
