// Every shipped task (data/tasks) solves at half its knots, in the default test run. The
// checks are recomputed from the knots, not read from the solver's report: SO(3) with the exact
// exponential, the dynamics (1a) along the exact parabola, (2c), the force bounds and cone, the
// end state, and for the double flips ∫Ω along the flip axis = 4π within 5 %. The full-size
// solves (and the re-integration by RK4) are srb_timing_full_slow_test.cc.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/a1/a1_srb_model.h"
#include "models/contact/terrain.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "optimization/srb_timing/srb_transcription.h"
#include "test/optimization/srb_timing/srb_test_tasks.h"

namespace caper::opt {
namespace {

constexpr double kTolerance = 1e-6;

bool InContact(const JumpTask& task, int phase, int foot) {
  const std::vector<std::string>& stance = task.phases[phase].stance_feet;
  return std::find(stance.begin(), stance.end(), task.feet[foot]) != stance.end();
}

class ShippedTaskReducedTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedTaskReducedTest, SolvesAtHalfTheKnots) {
  const JumpTask task = LoadTask(GetParam());
  SrbTimingOptions options;
  options.knot_scale = 0.5;
  const SrbPlan plan = SolveSrbTiming(task, options);
  std::cout << task.name << ": " << plan.report.backend_status << ", " << plan.report.iterations
            << " iterations, T =";
  for (double d : plan.durations) std::cout << " " << d;
  std::cout << "\n";
  ASSERT_TRUE(plan.ok()) << plan.report.backend_status << ", violation "
                         << plan.report.max_constraint_violation;
  EXPECT_LE(plan.report.max_constraint_violation, kTolerance);
  EXPECT_FALSE(plan.report.taylor_exponential);

  const SrbKnotTrajectory& knots = plan.knots;
  const int n = knots.num_intervals();
  for (const Eigen::Matrix3d& R : knots.rotation) {
    EXPECT_LE(math::OrthogonalityError(R), kTolerance);
  }
  EXPECT_LT((knots.position.col(n) - task.target_position).norm(), kTolerance);
  const Eigen::Matrix3d target =
      math::Exp(task.start_rotation_vector) * math::Exp(task.target_rotation_vector);
  EXPECT_LT(math::RotationError(target, knots.rotation[n]).norm(), kTolerance);
  for (size_t i = 0; i < task.phases.size(); ++i) {
    EXPECT_GE(plan.durations[i], task.phases[i].min_duration - kTolerance);
    EXPECT_LE(plan.durations[i], task.phases[i].max_duration + kTolerance);
  }
  EXPECT_GE(plan.total_time(), task.min_total_time - kTolerance);
  EXPECT_LE(plan.total_time(), task.max_total_time + kTolerance);

  // (1a) with the forces held: each interval lands on the next knot (the parabola is exact).
  const srb::SrbModel<double> model = a1::MakeA1SrbModel();
  double worst_defect = 0.0;
  for (int k = 0; k < n; ++k) {
    const double dt = knots.times[k + 1] - knots.times[k];
    const Eigen::Vector3d a = knots.forces[k].rowwise().sum() / model.mass() + model.gravity();
    const Eigen::Vector3d p =
        knots.position.col(k) + dt * knots.velocity.col(k) + 0.5 * dt * dt * a;
    const Eigen::Vector3d v = knots.velocity.col(k) + dt * a;
    worst_defect = std::max(worst_defect, (p - knots.position.col(k + 1)).norm());
    worst_defect = std::max(worst_defect, (v - knots.velocity.col(k + 1)).norm());
  }
  EXPECT_LT(worst_defect, 1e-5);

  // Forces and (2c) at both ends of every stance interval.
  ASSERT_EQ(task.foot_workspaces.size(), task.feet.size());
  for (int k = 0; k < n; ++k) {
    for (size_t s = 0; s < task.feet.size(); ++s) {
      const Eigen::Vector3d f = knots.forces[k].col(s);
      if (!plan.InContact(knots.interval_phase[k], static_cast<int>(s))) {
        EXPECT_EQ(f.norm(), 0.0);
        continue;
      }
      EXPECT_GE(f.z(), task.min_normal_force - 1e-4);
      EXPECT_LE(f.z(), task.max_normal_force + 1e-4);
      EXPECT_LE(f.head<2>().norm(), task.friction * f.z() + 1e-4);
      const FootWorkspace& w = task.foot_workspaces[s];
      ASSERT_EQ(w.foot, task.feet[s]);
      for (int j : {k, k + 1}) {
        const Eigen::Vector3d body = knots.rotation[j].transpose() *
                                     (knots.contact_positions[k].col(s) - knots.position.col(j));
        EXPECT_LE((body - w.center).norm(), w.radius + kTolerance) << task.feet[s] << " " << j;
      }
    }
  }

  // The rotation actually performed is the task's unwrapped rotation vector (the flips: 4π).
  const Eigen::Vector3d phi = task.target_rotation_vector;
  if (phi.norm() > 3.0 * std::numbers::pi) {
    const Eigen::Vector3d turned = testing::IntegratedAngularVelocity(knots);
    EXPECT_NEAR(turned.dot(phi.normalized()), 4.0 * std::numbers::pi,
                0.05 * 4.0 * std::numbers::pi);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ShippedTaskReducedTest, ::testing::ValuesIn(BuiltinTaskNames()));

TEST(ShippedTasksTest, ThereAreEightTasksAndTwoDoubleFlips) {
  int flips = 0;
  for (const std::string& name : BuiltinTaskNames()) {
    flips += LoadTask(name).target_rotation_vector.norm() > 3.0 * std::numbers::pi ? 1 : 0;
  }
  EXPECT_EQ(BuiltinTaskNames().size(), 8u);
  EXPECT_EQ(flips, 2);
}

// The terrain under the initial guess sets the clearance heights (SrbTranscription), so the guess
// must keep the COM above the terrain, and near its stance feet: |p_f - p| <= |c̄| + r is (2c)
// without the rotation, which the guess spins up while the feet stand. (A COM moving linearly
// to the target sank into the double barrel roll's 0.9 m box and made the problem infeasible.)
TEST(ShippedTasksTest, InitialGuessClearsTheTerrainAndStaysNearTheStanceFeet) {
  for (const std::string& name : BuiltinTaskNames()) {
    const JumpTask task = LoadTask(name);
    SrbTimingOptions options;
    options.knot_scale = 0.5;
    SrbTranscription transcription(task, options);
    const SrbKnotTrajectory guess = transcription.Extract(transcription.program().InitialValues());
    contact::Terrain terrain;
    for (const Platform& p : task.platforms) terrain.AddBox(p.center, 0.5 * p.size);
    for (int k = 0; k <= guess.num_intervals(); ++k) {
      const Eigen::Vector3d p = guess.position.col(k);
      EXPECT_GE(p.z(), terrain.HeightAt(p.x(), p.y()) + task.min_body_clearance - 1e-9)
          << name << " knot " << k;
    }
    for (int k = 0; k < guess.num_intervals(); ++k) {
      for (size_t s = 0; s < task.feet.size(); ++s) {
        if (!InContact(task, guess.interval_phase[k], static_cast<int>(s))) continue;
        const FootWorkspace& w = task.foot_workspaces[s];
        for (int j : {k, k + 1}) {
          const double reach = (guess.contact_positions[k].col(s) - guess.position.col(j)).norm();
          EXPECT_LE(reach, w.center.norm() + w.radius) << name << " " << task.feet[s] << " " << j;
        }
      }
    }
  }
}

}  // namespace
}  // namespace caper::opt
