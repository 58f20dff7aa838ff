#include "optimization/srb_timing/solve_srb_timing.h"

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/a1/a1_srb_model.h"
#include "optimization/nlp/derivative_checker.h"
#include "optimization/srb_timing/srb_transcription.h"
#include "test/optimization/srb_timing/srb_test_tasks.h"

namespace caper::opt {
namespace {

using testing::BarrelRoll;
using testing::IntegratedAngularVelocity;
using testing::LateralJump;
using testing::Reintegrate;

SrbTimingOptions Reduced(double scale) {
  SrbTimingOptions options;
  options.knot_scale = scale;
  return options;
}

// Every block's Jacobian and Hessian (and the assembled program's) against finite differences,
// at a perturbed initial guess, for a task with stance, two-leg and flight phases and a platform.
TEST(SrbTranscriptionTest, DerivativesOfEveryBlockMatchFiniteDifferences) {
  SrbTranscription transcription(BarrelRoll(), Reduced(0.2));
  Program& program = transcription.program();
  Eigen::VectorXd x = program.InitialValues();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += noise(rng);
  const DerivativeCheckReport report = DerivativeChecker().Check(program, x);
  EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
  // Every constraint set is among the checked entries.
  for (const auto& set : program.constraint_sets()) {
    bool found = false;
    for (const auto& e : report.entries) found |= e.block == set->name();
    EXPECT_TRUE(found) << set->name();
  }
}

TEST(SrbTranscriptionTest, RejectsAnUnknownStanceFoot) {
  JumpTask task = LateralJump();
  task.phases[0].stance_feet.push_back("XX");
  EXPECT_THROW(SrbTranscription(task, Reduced(0.2)), std::invalid_argument);
}

void ExpectValidPlan(const JumpTask& task, const SrbPlan& plan) {
  std::cout << task.name << ": " << plan.report.backend_status << ", " << plan.report.iterations
            << " iterations, " << plan.report.solve_time_s << " s, T =";
  for (double d : plan.durations) std::cout << " " << d;
  std::cout << "\n";
  ASSERT_TRUE(plan.ok()) << plan.report.backend_status << " viol "
                         << plan.report.max_constraint_violation << " so3 "
                         << plan.report.max_so3_error;
  EXPECT_LE(plan.report.max_constraint_violation, 1e-6);
  for (size_t i = 0; i < task.phases.size(); ++i) {
    EXPECT_GE(plan.durations[i], task.phases[i].min_duration - 1e-6);
    EXPECT_LE(plan.durations[i], task.phases[i].max_duration + 1e-6);
  }
  EXPECT_GE(plan.total_time(), task.min_total_time - 1e-6);
  EXPECT_LE(plan.total_time(), task.max_total_time + 1e-6);
  EXPECT_LT((plan.position.rightCols<1>() - task.target_position).norm(), 1e-6);
  for (const Eigen::Matrix3d& R : plan.knots.rotation) {
    EXPECT_LE(math::OrthogonalityError(R), 1e-6);
  }
  // The resampling is at 100 Hz and ends at T.
  EXPECT_NEAR(plan.times[1] - plan.times[0], 0.01, 1e-12);
  EXPECT_NEAR(plan.times.back(), plan.total_time(), 1e-9);
  // Forces: zero on feet in the air, inside the bounds and the cone on feet in contact.
  for (int k = 0; k < plan.knots.num_intervals(); ++k) {
    const int phase = plan.knots.interval_phase[k];
    for (size_t s = 0; s < plan.feet.size(); ++s) {
      const Eigen::Vector3d f = plan.knots.forces[k].col(s);
      if (!plan.InContact(phase, static_cast<int>(s))) {
        EXPECT_EQ(f.norm(), 0.0);
        continue;
      }
      EXPECT_GE(f.z(), task.min_normal_force - 1e-4);
      EXPECT_LE(f.z(), task.max_normal_force + 1e-4);
      EXPECT_LE(f.head<2>().norm(), task.friction * f.z() + 1e-4);
    }
  }
}

void ExpectReintegrationMatches(const SrbPlan& plan) {
  const srb::SrbState end = Reintegrate(plan.knots, a1::MakeA1SrbModel());
  const int n = plan.knots.num_intervals();
  EXPECT_LT((end.position - plan.knots.position.col(n)).norm(), 0.02);
  const double angle = math::RotationError(plan.knots.rotation[n], end.rotation).norm();
  std::cout << "re-integration: " << (end.position - plan.knots.position.col(n)).norm() << " m, "
            << angle * 180.0 / std::numbers::pi << " deg\n";
  EXPECT_LT(angle, 2.0 * std::numbers::pi / 180.0);
}

TEST(SolveSrbTimingTest, LateralJumpSolvesAndReintegrates) {
  const JumpTask task = LateralJump();
  const SrbPlan plan = SolveSrbTiming(task, Reduced(1.0));
  ExpectValidPlan(task, plan);
  ExpectReintegrationMatches(plan);
}

// Reduced knots: the re-integration bound needs the full knot counts (slow test); the roll and
// the constraints are checked here.
TEST(SolveSrbTimingTest, BarrelRollRotatesOneTurn) {
  const JumpTask task = BarrelRoll();
  const SrbPlan plan = SolveSrbTiming(task, Reduced(0.4));
  ExpectValidPlan(task, plan);
  const Eigen::Vector3d turned = IntegratedAngularVelocity(plan.knots);
  EXPECT_NEAR(turned.x(), 2.0 * std::numbers::pi, 0.05 * 2.0 * std::numbers::pi);
}

// With eq. (3) the rotations drift off SO(3), but within the accumulated θ⁶/72 bound.
TEST(SolveSrbTimingTest, TaylorExponentialStaysWithinItsBound) {
  JumpTask task = BarrelRoll();
  task.taylor_exponential = true;
  const SrbPlan plan = SolveSrbTiming(task, Reduced(0.4));
  ASSERT_TRUE(plan.ok()) << plan.report.backend_status;
  EXPECT_TRUE(plan.report.taylor_exponential);
  EXPECT_TRUE(plan.report.so3_ok);
  EXPECT_LE(plan.report.max_so3_error, plan.report.so3_error_bound);
  EXPECT_GT(plan.report.max_so3_error, 1e-9);  // it really is the polynomial
}

TEST(SrbPlanTest, SamplesMatchTheKnotsAndStayOnSo3) {
  const SrbPlan plan = SolveSrbTiming(LateralJump(), Reduced(0.4));
  ASSERT_TRUE(plan.ok());
  for (int k = 0; k <= plan.knots.num_intervals(); ++k) {
    const SrbSample s = plan.SampleAt(plan.knots.times[k]);
    EXPECT_LT((s.position - plan.knots.position.col(k)).norm(), 2e-3) << k;
    EXPECT_LT(math::RotationError(plan.knots.rotation[k], s.rotation).norm(), 1e-2) << k;
    EXPECT_LE(math::OrthogonalityError(s.rotation), 1e-6);
  }
  // Phases and contact.
  EXPECT_EQ(plan.PhaseAt(0.0), 0);
  EXPECT_EQ(plan.PhaseAt(plan.total_time()), 1);
  EXPECT_TRUE(plan.InContact(0, 0));
  EXPECT_FALSE(plan.InContact(1, 0));
  const SrbSample flying = plan.SampleAt(plan.phase_start_times[1] + 0.05);
  EXPECT_EQ(flying.forces.norm(), 0.0);
  // Ballistic in flight: the sampled velocity changes by g per second.
  const SrbSample later = plan.SampleAt(plan.phase_start_times[1] + 0.1);
  EXPECT_NEAR((later.velocity - flying.velocity).z(), -9.81 * 0.05, 1e-3);
  // A stance foot does not move.
  const SrbSample a = plan.SampleAt(0.05);
  const SrbSample b = plan.SampleAt(plan.phase_start_times[1] - 0.05);
  EXPECT_LT((a.foot_positions - b.foot_positions).norm(), 1e-9);
}

}  // namespace
}  // namespace caper::opt
