#include "optimization/full_body/full_body_transcription.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "models/a1/a1_parameters.h"
#include "optimization/full_body/link_geometry.h"
#include "optimization/nlp/derivative_checker.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

using testing::A1Model;
using testing::HopReference;
using testing::HopTask;

FullBodyOptions ReducedOptions() {
  FullBodyOptions options;
  options.dt = 0.02;
  return options;
}

// The initial guess with a random perturbation (so no derivative is checked only at zero).
Eigen::VectorXd PerturbedGuess(FullBodyTranscription& t, double scale) {
  Program& program = t.program();
  program.Build();
  Eigen::VectorXd x = program.InitialValues();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-scale, scale);
  for (int i = 0; i < x.size(); ++i) x[i] += u(rng) * (1.0 + 0.01 * std::abs(x[i]));
  return x;
}

TEST(FullBodyTranscriptionTest, KnotsPerPhaseAreRoundedPhaseTimes) {
  const multibody::Model model = A1Model();
  FullBodyOptions options = ReducedOptions();
  FullBodyTranscription t(model, HopTask(2), HopReference(model, 0.134, 0.166), options);
  ASSERT_EQ(t.phase_knots().size(), 2u);
  EXPECT_EQ(t.phase_knots()[0], 7);  // round(6.7)
  EXPECT_EQ(t.phase_knots()[1], 8);  // round(8.3)
  EXPECT_EQ(t.num_knots(), 16);
  EXPECT_TRUE(t.InStance(6, 0));
  EXPECT_FALSE(t.InStance(7, 0));
  EXPECT_EQ(t.force_index(8, 1), -1);
}

TEST(FullBodyTranscriptionTest, DerivativesOfEveryBlockMatchFiniteDifferences) {
  const multibody::Model model = A1Model();
  FullBodyOptions options = ReducedOptions();
  options.voltage_envelope = true;
  FullBodyTranscription t(model, HopTask(2), HopReference(model, 0.08, 0.08), options);
  const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
  const DerivativeCheckReport report = DerivativeChecker(1e-6).Check(t.program(), x);
  // Every block is listed (dynamics per phase, integration, stance, COM, friction, voltage,
  // geometry, two costs, the program).
  EXPECT_GE(report.entries.size(), 10u);
  EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
}

TEST(FullBodyTranscriptionTest, DerivativesOfTheClearanceRowsMatchAcrossAPlatformEdge) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(2);
  // A box whose edge (x = 0.1 m) runs between the front and rear legs: the knees and feet cross
  // the step of the smooth terrain there.
  task.platforms.push_back(
      {"box", Eigen::Vector3d(0.3, 0.0, 0.05), Eigen::Vector3d(0.4, 1.0, 0.1)});
  FullBodyTranscription t(model, task, HopReference(model, 0.08, 0.08), ReducedOptions());
  const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
  const DerivativeCheckReport report = DerivativeChecker(1e-6).Check(t.program(), x);
  EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
}

TEST(FullBodyTranscriptionTest, SmoothTerrainIsTheBoxTopInsideAndTheGroundBeyondItsEdge) {
  const std::vector<PlatformFootprint> box = {{0.0, 0.0, 0.5, 0.3, 0.4}};
  const double w = 0.005, g = 0.025;
  auto h = [&](double x, double y) { return SmoothTerrainHeight(box, w, g, x, y); };
  EXPECT_NEAR(h(0.0, 0.0), 0.4, 1e-9);
  EXPECT_NEAR(h(0.2, -0.1), 0.4, 1e-9);
  EXPECT_GE(h(0.5, 0.0), 0.99 * 0.4);  // at the true edge: conservative
  EXPECT_GE(h(0.0, -0.3), 0.99 * 0.4);
  EXPECT_LE(h(0.5 + 15 * w, 0.0), 1e-4 * 0.4 + 1e-12);  // 7.5 cm beyond: the ground
  EXPECT_LE(h(0.0, 0.3 + 15 * w), 1e-4 * 0.4 + 1e-12);
  EXPECT_LT(h(0.52, 0.0), h(0.51, 0.0));  // falls monotonically across the edge
  EXPECT_EQ(SmoothTerrainHeight(std::vector<PlatformFootprint>{}, w, g, 0.1, 0.2), 0.0);
}

TEST(FullBodyTranscriptionTest, InvalidInputsThrow) {
  const multibody::Model model = A1Model();
  FullBodyReference ref = HopReference(model, 0.1, 0.1);
  EXPECT_THROW(FullBodyTranscription(model, HopTask(20), ref, ReducedOptions()),
               std::invalid_argument);  // a >= N
  FullBodyReference touchdown = ref;
  touchdown.durations.push_back(0.1);
  touchdown.stance.push_back({0});
  EXPECT_THROW(FullBodyTranscription(model, HopTask(1), touchdown, ReducedOptions()),
               std::invalid_argument);
  FullBodyReference bad = ref;
  bad.stance[0].push_back(7);
  EXPECT_THROW(FullBodyTranscription(model, HopTask(1), bad, ReducedOptions()),
               std::invalid_argument);
}

// The orientation parameterization has no singularity: a reference that turns 720° about the body
// x axis over the flight is followed exactly by δ = 0 and the reference's own angular velocity.
TEST(FullBodyTranscriptionTest, DoubleFlipReferenceIsIntegratedExactly) {
  const multibody::Model model = A1Model();
  FullBodyTranscription t(
      model, HopTask(2), HopReference(model, 0.1, 0.4, Eigen::Vector3d(4 * std::numbers::pi, 0, 0)),
      ReducedOptions());
  Program& program = t.program();
  program.Build();
  const Eigen::VectorXd x = program.InitialValues();
  Eigen::VectorXd g(program.num_constraints());
  program.EvaluateConstraints(x, g);
  const int offset = program.ConstraintOffset("fb_integration");
  double worst_rotation = 0.0;
  for (int k = 0; k < t.num_intervals(); ++k) {
    worst_rotation =
        std::max(worst_rotation, g.segment<3>(offset + 18 * k + 3).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst_rotation, 1e-12);
  // The last knot's reference is 4π away from the first one's but the same rotation matrix.
  EXPECT_LT((t.knot_data().reference_rotation.back() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

}  // namespace
}  // namespace caper::opt
