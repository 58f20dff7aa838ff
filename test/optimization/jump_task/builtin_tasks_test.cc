// The paper's jumps as shipped in data/tasks: each loads, is consistent, and says what §IV-A
// and Table II say.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "framework/math/so3.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/jump_task/jump_task_validator.h"

namespace caper::opt {
namespace {

using Names = std::vector<std::string>;

TEST(JumpTaskBuiltinTest, ThePapersEightJumpsShip) {
  EXPECT_EQ(BuiltinTaskNames(),
            (Names{"barrel_roll", "diagonal_jump", "double_backflip", "double_barrel_roll",
                   "forward_jump", "lateral_jump", "lateral_jump_down", "spin_jump_90"}));
}

TEST(JumpTaskBuiltinTest, EveryTaskLoadsAndIsConsistent) {
  for (const std::string& name : BuiltinTaskNames()) {
    SCOPED_TRACE(name);
    const JumpTask t = LoadTask(name);
    EXPECT_EQ(t.name, name);
    EXPECT_FALSE(t.description.empty());
    EXPECT_EQ(t.robot, "a1");
    EXPECT_EQ(t.feet, (Names{"FR", "FL", "RR", "RL"}));
    EXPECT_NO_THROW(ValidateJumpTask(t));
    EXPECT_EQ(t.foot_workspaces.size(), 4u);
    EXPECT_TRUE(t.phases.back().stance_feet.empty());
    EXPECT_EQ(t.phases.front().stance_feet, t.feet);
    // Knots at 10-20 ms per step at the initial guess.
    for (const ContactPhase& ph : t.phases) {
      const double dt = ph.initial_duration / ph.knots;
      EXPECT_GE(dt, 0.01) << ph.name;
      EXPECT_LE(dt, 0.025) << ph.name;
    }
    // Starts and lands at the nominal COM height over the surface under it.
    const double start_height =
        t.start_position.z() - TerrainHeightAt(t, t.start_position.x(), t.start_position.y());
    EXPECT_NEAR(start_height, 0.27, 1e-12);
    EXPECT_NEAR(t.target_position.z(), 0.27, 1e-12);  // every jump lands on the ground
    EXPECT_EQ(SurfaceIndexAt(t, t.target_position.x(), t.target_position.y()), -1);
  }
}

// Table II in 10 ms units; the phase's duration bounds must hold the paper's optimum with margin.
TEST(JumpTaskBuiltinTest, PaperTimingsLieInsideTheBounds) {
  const std::vector<std::pair<std::string, std::vector<double>>> table = {
      {"lateral_jump", {50, 28}},       {"lateral_jump_down", {52, 35}},
      {"spin_jump_90", {56, 31}},       {"diagonal_jump", {54, 30, 33}},
      {"barrel_roll", {51, 32, 35}},    {"double_barrel_roll", {52, 34, 55}},
      {"double_backflip", {50, 33, 69}}};
  for (const auto& [name, timings] : table) {
    SCOPED_TRACE(name);
    const JumpTask t = LoadTask(name);
    ASSERT_EQ(t.phases.size(), timings.size());
    double total = 0.0;
    for (size_t i = 0; i < timings.size(); ++i) {
      const double T = 0.01 * timings[i];
      total += T;
      EXPECT_LE(t.phases[i].min_duration, T - 0.05) << i;
      EXPECT_GE(t.phases[i].max_duration, T + 0.05) << i;
      EXPECT_NEAR(T / t.phases[i].knots, 0.02, 0.002) << i;
    }
    EXPECT_LT(t.min_total_time, total);
    EXPECT_GT(t.max_total_time, total);
  }
}

TEST(JumpTaskBuiltinTest, SchedulesFollowSectionIVA) {
  EXPECT_EQ(LoadTask("lateral_jump").phases.size(), 2u);
  EXPECT_EQ(LoadTask("lateral_jump_down").phases.size(), 2u);
  EXPECT_EQ(LoadTask("spin_jump_90").phases.size(), 2u);
  for (const char* name : {"forward_jump", "diagonal_jump", "double_backflip"}) {
    const JumpTask t = LoadTask(name);
    ASSERT_EQ(t.phases.size(), 3u) << name;
    EXPECT_EQ(t.phases[1].stance_feet, (Names{"RR", "RL"})) << name;
  }
  // A roll about +x is pushed last by the right pair: an upward force at y < 0 on the pivot side.
  for (const char* name : {"barrel_roll", "double_barrel_roll"}) {
    const JumpTask t = LoadTask(name);
    ASSERT_EQ(t.phases.size(), 3u) << name;
    EXPECT_EQ(t.phases[1].stance_feet, (Names{"FR", "RR"})) << name;
    EXPECT_LT(t.target_position.y(), t.start_position.y()) << name;  // rolls toward -y
  }
}

TEST(JumpTaskBuiltinTest, RotationsAreUnwrapped) {
  EXPECT_TRUE(
      LoadTask("barrel_roll")
          .target_rotation_vector.isApprox(Eigen::Vector3d(2 * std::numbers::pi, 0, 0), 1e-14));
  EXPECT_TRUE(
      LoadTask("double_barrel_roll")
          .target_rotation_vector.isApprox(Eigen::Vector3d(4 * std::numbers::pi, 0, 0), 1e-14));
  EXPECT_TRUE(
      LoadTask("double_backflip")
          .target_rotation_vector.isApprox(Eigen::Vector3d(0, -4 * std::numbers::pi, 0), 1e-14));
  EXPECT_TRUE(
      LoadTask("spin_jump_90")
          .target_rotation_vector.isApprox(Eigen::Vector3d(0, 0, std::numbers::pi / 2), 1e-14));
  const JumpTask diagonal = LoadTask("diagonal_jump");
  EXPECT_TRUE(
      diagonal.target_rotation_vector.isApprox(Eigen::Vector3d(0, 0, std::numbers::pi / 4), 1e-14));
  EXPECT_TRUE(diagonal.target_position.head<2>().isApprox(Eigen::Vector2d(0.4, -0.3)));
  EXPECT_NEAR(LoadTask("lateral_jump").target_position.y(), 0.3, 1e-15);
  EXPECT_NEAR(LoadTask("forward_jump").target_position.x(), 0.6, 1e-15);
}

// Off a box: the box is under every start foot and under no landing foot, at the paper's heights.
TEST(JumpTaskBuiltinTest, BoxesAreUnderTheStartFeetOnly) {
  const std::vector<std::pair<std::string, double>> boxes = {{"lateral_jump_down", 0.2},
                                                             {"barrel_roll", 0.4},
                                                             {"double_barrel_roll", 0.9},
                                                             {"double_backflip", 2.0}};
  for (const auto& [name, height] : boxes) {
    SCOPED_TRACE(name);
    const JumpTask t = LoadTask(name);
    ASSERT_EQ(t.platforms.size(), 1u);
    EXPECT_NEAR(t.platforms[0].top(), height, 1e-12);
    for (const FootWorkspace& ws : t.foot_workspaces) {
      const Eigen::Vector3d start =
          t.start_position + math::Exp(t.start_rotation_vector) * ws.center;
      const Eigen::Vector3d land =
          t.target_position + math::Exp(t.target_rotation_vector) * ws.center;
      EXPECT_EQ(SurfaceIndexAt(t, start.x(), start.y()), 0) << ws.foot;
      EXPECT_EQ(SurfaceIndexAt(t, land.x(), land.y()), -1) << ws.foot;
    }
  }
  for (const char* flat : {"lateral_jump", "spin_jump_90", "diagonal_jump", "forward_jump"}) {
    EXPECT_TRUE(LoadTask(flat).platforms.empty()) << flat;
  }
}

}  // namespace
}  // namespace caper::opt
