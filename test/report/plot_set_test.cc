#include "report/plot_set.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "report/run_data.h"
#include "test/report/synthetic_run.h"

namespace caper::report {
namespace {

TEST(PlotSetTest, EulerAnglesStayContinuousThroughAFlip) {
  // A full backflip about y: pitch must read 0 -> -360 deg without jumps (ZYX's pitch alone
  // folds at +-90 deg; the other triple of the pair takes over there).
  std::vector<double> qx, qy, qz, qw;
  const int n = 721;
  for (int k = 0; k < n; ++k) {
    const double angle = -2 * std::numbers::pi * k / (n - 1);
    qx.push_back(0);
    qy.push_back(std::sin(angle / 2));
    qz.push_back(0);
    qw.push_back(std::cos(angle / 2));
  }
  const auto euler = ContinuousEuler(qx, qy, qz, qw);
  ASSERT_EQ(euler.size(), qx.size());
  for (int k = 1; k < n; ++k) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_LT(std::abs(euler[k][i] - euler[k - 1][i]), 0.05) << "sample " << k << " angle " << i;
    }
  }
  EXPECT_NEAR(euler.back()[1], -2 * std::numbers::pi, 1e-6);
  EXPECT_NEAR(std::remainder(euler.back()[0], 2 * std::numbers::pi), 0, 1e-6);
}

TEST(PlotSetTest, BuildsThePaperPlotsAndKeepsPeaks) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.peak_torque_nm = 30.0;
  testing::WriteSyntheticRun(dir, options);
  const RunData run = LoadRun(dir);
  const PlotSet plots = BuildPlotSet(run);
  EXPECT_EQ(plots.time.size(), 1201u);  // 1.2 s at 1 kHz: below kMaxSamples, not thinned
  const std::vector<std::string> groups = plots.Groups();
  EXPECT_EQ(groups, (std::vector<std::string>{"com", "orientation", "joints", "torques", "speeds",
                                              "forces", "mode"}));
  for (const Plot& plot : plots.plots) {
    for (const PlotLine& line : plot.lines) {
      ASSERT_TRUE(plots.series.count(line.key)) << line.key;
      EXPECT_EQ(plots.series.at(line.key).size(), plots.time.size()) << line.key;
    }
  }
  const RunPeaks peaks = ComputePeaks(run);
  ASSERT_TRUE(peaks.has_torque);
  EXPECT_NEAR(peaks.torque, 30.0, 0.05);
  EXPECT_EQ(peaks.torque_joint.substr(3), "calf");
  EXPECT_NEAR(peaks.torque_time, 0.32, 0.002);
  ASSERT_TRUE(peaks.has_tracking);
  EXPECT_NEAR(peaks.tracking, 0.01, 1e-4);  // the synthetic q_des is q + 0.01 (CSV rounding)
}

TEST(PlotSetTest, ThinningKeepsTheLargestTorque) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.duration_s = 5.0;  // 5001 rows: thinned 3:1
  options.peak_torque_nm = 31.0;
  testing::WriteSyntheticRun(dir, options);
  const PlotSet plots = BuildPlotSet(LoadRun(dir));
  EXPECT_LE(plots.time.size(), static_cast<std::size_t>(PlotSet::kMaxSamples));
  double largest = 0;
  for (const char* leg : {"FR", "FL", "RR", "RL"}) {
    for (double v : plots.series.at(std::string(leg) + "_calf_tau")) largest = std::max(largest, v);
  }
  EXPECT_NEAR(largest, 31.0, 0.05);
}

}  // namespace
}  // namespace caper::report
