#include "framework/math/breakpoints.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace caper::math {
namespace {

// Reference lookup by linear scan.
int ScanSegment(const std::vector<double>& t, double x) {
  const int last = static_cast<int>(t.size()) - 2;
  int i = 0;
  while (i < last && x >= t[i + 1]) ++i;
  return i;
}

std::vector<double> UniformTimes(int n, double start, double step) {
  std::vector<double> t;
  for (int i = 0; i <= n; ++i) t.push_back(start + i * step);
  return t;
}

std::vector<double> NonUniformTimes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.001, 0.3);
  std::vector<double> t = {-0.7};
  for (int i = 0; i < n; ++i) t.push_back(t.back() + step(rng));
  return t;
}

void ExpectLookupMatchesScan(const std::vector<double>& t) {
  const Breakpoints grid(t);
  const int n = grid.num_segments();
  for (int i = 0; i <= n; ++i) {
    // Exactly at t_i: the segment starting there (the last one at t_n).
    EXPECT_EQ(grid.SegmentIndex(t[i]), std::min(i, n - 1)) << i;
    const double below = std::nextafter(t[i], -std::numeric_limits<double>::infinity());
    const double above = std::nextafter(t[i], std::numeric_limits<double>::infinity());
    EXPECT_EQ(grid.SegmentIndex(below), ScanSegment(t, below)) << i;
    EXPECT_EQ(grid.SegmentIndex(above), ScanSegment(t, above)) << i;
  }
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> time(t.front(), t.back());
  for (int k = 0; k < 1000; ++k) {
    const double x = time(rng);
    EXPECT_EQ(grid.SegmentIndex(x), ScanSegment(t, x)) << x;
  }
}

TEST(BreakpointsTest, DetectsUniformSpacing) {
  EXPECT_TRUE(Breakpoints(UniformTimes(100, 0.0, 0.01)).is_uniform());
  EXPECT_TRUE(Breakpoints({0.0, 1.0}).is_uniform());
  EXPECT_FALSE(Breakpoints({0.0, 1.0, 3.0}).is_uniform());
  EXPECT_FALSE(Breakpoints(NonUniformTimes(20, 1)).is_uniform());
}

TEST(BreakpointsTest, UniformLookupIsExactAtAndAroundEveryBreakpoint) {
  // i * 0.01 is not exactly uniform in floating point; the lookup must still be exact.
  ExpectLookupMatchesScan(UniformTimes(100, 0.0, 0.01));
  ExpectLookupMatchesScan(UniformTimes(1000, -3.3, 0.001));
  ExpectLookupMatchesScan(UniformTimes(7, 1e5, 0.1));
  ExpectLookupMatchesScan({2.0, 3.0});
}

TEST(BreakpointsTest, NonUniformLookupIsExactAtAndAroundEveryBreakpoint) {
  ExpectLookupMatchesScan(NonUniformTimes(50, 2));
  ExpectLookupMatchesScan({0.0, 1e-9, 1.0, 1.0 + 1e-12, 5.0});
}

TEST(BreakpointsTest, OutsideTheRangeUsesTheEndSegments) {
  const Breakpoints grid({0.0, 0.5, 2.0});
  EXPECT_EQ(grid.SegmentIndex(-10.0), 0);
  EXPECT_EQ(grid.SegmentIndex(10.0), 1);
  EXPECT_EQ(grid.SegmentIndex(std::nan("")), 0);
  EXPECT_EQ(grid.Clamp(-1.0), 0.0);
  EXPECT_EQ(grid.Clamp(3.0), 2.0);
  EXPECT_EQ(grid.Clamp(1.5), 1.5);
  EXPECT_EQ(grid.num_segments(), 2);
  EXPECT_EQ(grid.duration(1), 1.5);
}

void ExpectInvalid(const std::vector<double>& t, const std::string& message) {
  try {
    Breakpoints grid(t, "Owner");
    FAIL() << "expected std::invalid_argument: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(error.what(), message);
  }
}

TEST(BreakpointsTest, RejectsBadBreakpoints) {
  ExpectInvalid({}, "Owner: need at least 2 breakpoints, got 0");
  ExpectInvalid({1.0}, "Owner: need at least 2 breakpoints, got 1");
  ExpectInvalid({0.0, std::nan(""), 1.0}, "Owner: breakpoint t[1] is not finite");
  ExpectInvalid({0.0, 1.0, std::numeric_limits<double>::infinity()},
                "Owner: breakpoint t[2] is not finite");
  ExpectInvalid({0.0, 0.5, 0.5},
                "Owner: breakpoints must be strictly increasing, but t[2] = 0.5 is not greater "
                "than t[1] = 0.5");
  ExpectInvalid({0.0, 0.3, 0.2},
                "Owner: breakpoints must be strictly increasing, but t[2] = 0.20000000000000001 is "
                "not greater than t[1] = 0.29999999999999999");
}

}  // namespace
}  // namespace caper::math
