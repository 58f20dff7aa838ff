#include "report/replay_frames.h"

#include <gtest/gtest.h>

#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "report/report_input_error.h"
#include "test/report/synthetic_run.h"

namespace caper::report {
namespace {

TEST(ReplayFramesTest, PlacesTheA1ShapesFromTheLog) {
  const std::string dir = testing::FreshTestDir();
  testing::WriteSyntheticRun(dir);
  const RunData run = LoadRun(dir);
  const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath());
  const ReplayFrames frames = ComputeReplayFrames(model, run, 100);
  EXPECT_EQ(frames.num_frames(), 121);  // 0 .. 1.2 s at 100 Hz
  EXPECT_DOUBLE_EQ(frames.times.back(), 1.2);
  ASSERT_EQ(frames.shapes.size(), model.collisions.size());
  EXPECT_EQ(frames.poses.size(), frames.shapes.size() * 7 * 121);
  ASSERT_EQ(frames.feet.size(), 4u);
  for (int foot : frames.feet) {
    ASSERT_GE(foot, 0);
    EXPECT_EQ(frames.shapes[foot].role, "foot");
    EXPECT_FALSE(frames.shapes[foot].box);
    // Standing at t = 0 with the standing pose: the feet are about 0.27 m below the base.
    EXPECT_NEAR(frames.Position(0, foot).z(), 0.0, 0.05);
  }
  int trunk = -1;
  for (std::size_t s = 0; s < frames.shapes.size(); ++s) {
    if (frames.shapes[s].role == "trunk") trunk = static_cast<int>(s);
  }
  ASSERT_GE(trunk, 0);
  EXPECT_NEAR(frames.Position(0, trunk).z(), 0.27, 0.05);
  // The hop ends 0.2 m forward.
  EXPECT_NEAR(frames.base_path.back().x(), 0.2, 1e-9);
  EXPECT_EQ(frames.forces.size(), 121u * 12);
  EXPECT_EQ(frames.mode.size(), 121u);
  EXPECT_EQ(frames.ref_path.size(), 121u);
}

TEST(ReplayFramesTest, UnknownJointIsBadInput) {
  const std::string dir = testing::FreshTestDir();
  testing::WriteSyntheticRun(dir);
  RunData run = LoadRun(dir);
  run.joints[0] = "FR_shoulder";
  const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath());
  EXPECT_THROW(ComputeReplayFrames(model, run, 100), ReportInputError);
}

}  // namespace
}  // namespace caper::report
