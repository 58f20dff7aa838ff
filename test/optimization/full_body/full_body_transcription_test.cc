#include "optimization/full_body/full_body_transcription.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"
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

// The initial guess x and the program's constraint values g there.
struct GuessValues {
  Eigen::VectorXd x, g;
};
GuessValues ConstraintsAtGuess(FullBodyTranscription& t) {
  Program& program = t.program();
  program.Build();
  GuessValues v{program.InitialValues(), Eigen::VectorXd(program.num_constraints())};
  program.EvaluateConstraints(v.x, v.g);
  return v;
}

// |g|_∞ over the first `rows` rows of constraint set `name`.
double WorstRows(const Program& program, const Eigen::VectorXd& g, const std::string& name,
                 int rows) {
  return g.segment(program.ConstraintOffset(name), rows).lpNorm<Eigen::Infinity>();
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

TEST(FullBodyTranscriptionTest, TheTaskSetsTheKnotStepAndTheTranscription) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(2);
  task.full_body.dt = 0.02;
  task.full_body.momentum_transcription = true;
  auto has_set = [](FullBodyTranscription& t, const std::string& name) {
    for (const auto& set : t.program().constraint_sets()) {
      if (set->name() == name) return true;
    }
    return false;
  };
  FullBodyTranscription from_task(model, task, HopReference(model, 0.134, 0.166), {});
  EXPECT_EQ(from_task.dt(), 0.02);
  EXPECT_EQ(from_task.phase_knots()[0], 7);  // round(0.134 / 0.02)
  EXPECT_TRUE(has_set(from_task, "fb_momentum"));
  FullBodyOptions options;
  options.dt = 0.04;  // the caller's dt wins over the task's
  FullBodyTranscription from_options(model, HopTask(2), HopReference(model, 0.134, 0.166), options);
  EXPECT_EQ(from_options.dt(), 0.04);
  EXPECT_EQ(from_options.phase_knots()[0], 3);  // round(3.35)
  EXPECT_FALSE(has_set(from_options, "fb_momentum"));
  FullBodyOptions own;
  own.task_transcription = false;  // the options' own transcription, whatever the task asks
  FullBodyTranscription from_own(model, task, HopReference(model, 0.134, 0.166), own);
  EXPECT_FALSE(has_set(from_own, "fb_momentum"));
  EXPECT_TRUE(has_set(from_own, "fb_dynamics"));
  // The task's contact model: off, its options are off whatever the caller's.
  EXPECT_TRUE(WithTaskSettings({}, task.full_body).rolling_feet);
  task.full_body.rolling_contact = false;
  const FullBodyOptions centres = WithTaskSettings({}, task.full_body);
  EXPECT_FALSE(centres.contact_below_foot);
  EXPECT_FALSE(centres.rolling_feet);
}

// full_body.phase_dt: the stance at 10 ms and the flight at 20 ms. Each interval reads its own
// step (the guess, the integration and dynamics rows, MaxDynamicsResidual's recomputation), and
// the plan is sampled on the 10 ms grid, linearly between the flight's knots.
TEST(FullBodyTranscriptionTest, PhaseKnotStepsSetEachPhasesKnotsAndThePlanGrid) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(2);
  task.full_body.dt = 0.01;
  task.full_body.phase_dt = {{"flight", 0.02}};
  const FullBodyReference reference = HopReference(model, 0.134, 0.166);
  FullBodyTranscription t(model, task, reference, {});
  ASSERT_EQ(t.phase_knots(), (std::vector<int>{13, 8}));  // round(13.4), round(8.3)
  EXPECT_EQ(t.interval_dt(12), 0.01);
  EXPECT_EQ(t.interval_dt(13), 0.02);

  Program& program = t.program();
  const GuessValues guess = ConstraintsAtGuess(t);
  // The guess steps from knot to knot with the interval's dt, as the integration rows do.
  EXPECT_LT(WorstRows(program, guess.g, "fb_integration", 18 * t.num_intervals()), 1e-9);
  // The dynamics rows are (4) at each interval's step, as MaxDynamicsResidual recomputes it.
  const double worst = WorstRows(program, guess.g, "fb_dynamics", 18 * t.num_intervals());
  EXPECT_GT(worst, 1.0);  // the guess is not dynamically consistent
  EXPECT_NEAR(t.MaxDynamicsResidual(guess.x), worst, 1e-9 * worst);
  // So are the momentum-balance base rows.
  task.full_body.momentum_transcription = true;
  FullBodyTranscription m(model, task, reference, {});
  const GuessValues balance = ConstraintsAtGuess(m);
  const double worst_joint =
      WorstRows(m.program(), balance.g, "fb_dynamics", 12 * m.num_intervals());
  const double worst_base = WorstRows(m.program(), balance.g, "fb_momentum", 6 * m.num_intervals());
  EXPECT_GT(worst_base, 1.0);
  EXPECT_NEAR(m.MaxDynamicsResidual(balance.x), std::max(worst_joint, worst_base),
              1e-9 * std::max(worst_joint, worst_base));
  task.full_body.momentum_transcription = false;

  const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
  EXPECT_TRUE(DerivativeChecker(1e-6).Check(program, x).Passed(1e-5));
  const JointPlan knots = t.KnotPlan(x);
  const JointPlan plan = t.PlanFromSolution(x);
  EXPECT_EQ(plan.dt, 0.01);
  ASSERT_EQ(plan.num_knots(), 13 + 2 * 8 + 1);
  EXPECT_NEAR(plan.posing_time, 0.13 + (8 - 2) * 0.02, 1e-12);  // knot N − a, a = 2
  for (int k = 0; k < t.num_knots(); ++k) {
    const int j = k <= 13 ? k : 13 + 2 * (k - 13);
    EXPECT_LT((plan.q.col(j) - knots.q.col(k)).norm(), 1e-12) << k;
    EXPECT_LT((plan.foot_positions.col(j) - knots.foot_positions.col(k)).norm(), 1e-12) << k;
    if (k > 13) {  // a flight midpoint: the mean of its knots
      const Eigen::VectorXd mean = 0.5 * (knots.v.col(k - 1) + knots.v.col(k));
      EXPECT_LT((plan.v.col(j - 1) - mean).norm(), 1e-12) << k;
    }
  }

  // The caller's dt is one step for every phase.
  FullBodyOptions uniform;
  uniform.dt = 0.02;
  FullBodyTranscription u(model, task, reference, uniform);
  EXPECT_EQ(u.phase_knots(), (std::vector<int>{7, 8}));
  EXPECT_EQ(u.interval_dt(0), 0.02);
  EXPECT_EQ(u.PlanFromSolution(u.program().InitialValues()).dt, 0.02);
}

// A 720° roll over a flight at 20 ms (20 intervals) written at 10 ms: each midpoint's base
// orientation lies halfway between its knots', also where the roll passes 180° and the knots'
// quaternions (w >= 0) change sign.
TEST(FullBodyTranscriptionTest, PhaseKnotStepsInterpolateTheBaseThroughAFlip) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(2);
  task.full_body.dt = 0.01;
  task.full_body.phase_dt = {{"flight", 0.02}};
  FullBodyTranscription t(
      model, task, HopReference(model, 0.1, 0.4, Eigen::Vector3d(4 * std::numbers::pi, 0, 0)), {});
  t.program().Build();
  const Eigen::VectorXd x = t.program().InitialValues();
  const JointPlan knots = t.KnotPlan(x);
  const JointPlan plan = t.PlanFromSolution(x);
  const auto rotation = [](const JointPlan& p, int j) {
    return math::QuaternionToRotation(Eigen::Vector4d(p.q.col(j).segment<4>(3)));
  };
  ASSERT_EQ(t.phase_knots(), (std::vector<int>{10, 20}));
  int crossings = 0;
  for (int k = 10; k < t.num_intervals(); ++k) {  // the flight's intervals
    const Eigen::Matrix3d r0 = rotation(knots, k), r1 = rotation(knots, k + 1);
    const double step = math::Log(Eigen::Matrix3d(r0.transpose() * r1)).norm();
    const Eigen::Matrix3d mid = rotation(plan, 10 + 2 * (k - 10) + 1);
    EXPECT_NEAR(math::Log(Eigen::Matrix3d(r0.transpose() * mid)).norm(), 0.5 * step, 1e-9) << k;
    EXPECT_NEAR(math::Log(Eigen::Matrix3d(mid.transpose() * r1)).norm(), 0.5 * step, 1e-9) << k;
    crossings += knots.q.col(k).segment<4>(3).dot(knots.q.col(k + 1).segment<4>(3)) < 0.0;
  }
  EXPECT_GE(crossings, 1);  // the case the hemisphere flip is for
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
  // A 0.1 m box whose edge (x = 0.155 m) puts the front foot spheres (x ≈ 0.18 m) in the middle
  // of the smooth step (the footprint grows by g = 0.025 m).
  task.platforms.push_back(
      {"box", Eigen::Vector3d(0.355, 0.0, 0.05), Eigen::Vector3d(0.4, 1.0, 0.1)});
  FullBodyTranscription t(model, task, HopReference(model, 0.08, 0.08), ReducedOptions());
  const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
  const DerivativeCheckReport report = DerivativeChecker(1e-6).Check(t.program(), x);
  EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
}

// FullBodyOptions::exact_hessian: every block's λᵀ∇²g (and the costs' ∇²f) against central
// differences of its exact first derivatives, at a random point with joint friction, the voltage
// band and a platform edge under the front feet (so the terrain's second derivatives count), for
// both knot steps (knot_step.h: the world-frame one adds the Exp(ω dt) ν terms).
TEST(FullBodyTranscriptionTest, ExactHessiansOfEveryBlockMatchFiniteDifferences) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(2);
  task.full_body.joint_friction = true;
  task.platforms.push_back(
      {"box", Eigen::Vector3d(0.355, 0.0, 0.05), Eigen::Vector3d(0.4, 1.0, 0.1)});
  for (const bool world_frame : {false, true}) {
    SCOPED_TRACE(world_frame ? "world-frame step" : "SE(3) step");
    FullBodyOptions options = ReducedOptions();
    options.exact_hessian = true;
    options.world_frame_step = world_frame;
    options.voltage_envelope = true;
    FullBodyTranscription t(model, task, HopReference(model, 0.06, 0.06), options);
    const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
    ASSERT_TRUE(t.program().HasExactHessian());
    // Steps of 1e-5: the trunk rows (Σ u⁸, large away from the trunk) have Jacobian entries whose
    // differences at 1e-6 carry ~1e-5 of roundoff, and larger steps truncate more; at 1e-5 the
    // geometry Hessian's worst relative error is 2e-6.
    const DerivativeCheckReport report = DerivativeChecker(1e-5).Check(t.program(), x);
    std::vector<std::string> with_hessian;
    for (const DerivativeCheckEntry& e : report.entries) {
      if (e.kind == "hessian") with_hessian.push_back(e.block);
    }
    for (const char* block :
         {"fb_dynamics", "fb_integration", "fb_stance_feet", "fb_initial_com", "fb_final_com",
          "fb_friction", "fb_voltage", "fb_geometry", "fb_tracking", "fb_torque", "program"}) {
      EXPECT_NE(std::find(with_hessian.begin(), with_hessian.end(), block), with_hessian.end())
          << block;
    }
    EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
  }
}

// The momentum-balance base rows with the world-frame step: first derivatives of every block
// (fb_momentum included, fb_dynamics down to its joint rows), with the base position stepped by
// the body velocity (fb_integration's 18 rows) or by the COM's trapezoid (com_step: fb_momentum
// 3 rows more, fb_integration 3 fewer); no Hessian for them, so asking for one is refused.
TEST(FullBodyTranscriptionTest, MomentumBalanceRowsHaveExactFirstDerivatives) {
  const multibody::Model model = A1Model();
  FullBodyOptions options = ReducedOptions();
  options.world_frame_step = true;
  options.base_dynamics = FullBodyBaseDynamics::kMomentumBalance;
  for (const bool com_step : {false, true}) {
    SCOPED_TRACE(com_step ? "com_step" : "body-velocity step");
    options.com_step = com_step;
    FullBodyTranscription t(model, HopTask(2), HopReference(model, 0.08, 0.08), options);
    const auto size_of = [&t](const std::string& name) {
      for (const auto& set : t.program().constraint_sets()) {
        if (set->name() == name) return set->size();
      }
      return -1;
    };
    EXPECT_EQ(size_of("fb_momentum"), (com_step ? 9 : 6) * t.num_intervals());
    EXPECT_EQ(size_of("fb_integration"), (com_step ? 15 : 18) * t.num_intervals());
    EXPECT_EQ(size_of("fb_dynamics"), 12 * t.num_intervals());
    const Eigen::VectorXd x = PerturbedGuess(t, 0.05);
    const DerivativeCheckReport report = DerivativeChecker(1e-6).Check(t.program(), x);
    bool momentum_checked = false;
    for (const DerivativeCheckEntry& e : report.entries) {
      momentum_checked |= e.block == "fb_momentum";
    }
    EXPECT_TRUE(momentum_checked);
    EXPECT_TRUE(report.Passed(1e-5)) << report.ToString();
  }
  options.exact_hessian = true;
  EXPECT_THROW(FullBodyTranscription(model, HopTask(2), HopReference(model, 0.08, 0.08), options),
               std::invalid_argument);
}

// The solve's blocks on three threads (thread_local workspaces, closed-form Jacobians) give the
// numbers of one thread, bit for bit: both base transcriptions, so that every block is in one.
TEST(FullBodyTranscriptionTest, ThreadedEvaluationGivesTheNumbersOfOneThread) {
  const multibody::Model model = A1Model();
  for (const bool momentum : {false, true}) {
    FullBodyOptions options = ReducedOptions();
    options.world_frame_step = momentum;
    options.base_dynamics =
        momentum ? FullBodyBaseDynamics::kMomentumBalance : FullBodyBaseDynamics::kNewtonEuler;
    FullBodyTranscription serial(model, HopTask(2), HopReference(model, 0.08, 0.08), options);
    FullBodyTranscription threaded(model, HopTask(2), HopReference(model, 0.08, 0.08), options);
    serial.program().SetEvaluationThreads(1);
    threaded.program().SetEvaluationThreads(3);
    serial.program().Build();
    threaded.program().Build();
    ASSERT_EQ(threaded.program().evaluation_threads(), 3);
    const Eigen::VectorXd x = PerturbedGuess(serial, 0.05);
    const auto evaluate = [&x](Program& p) {
      Eigen::VectorXd g(p.num_constraints()), gradient(p.num_variables());
      Eigen::VectorXd jacobian(static_cast<Eigen::Index>(p.jacobian_pattern().size()));
      for (int call = 0; call < 2; ++call) {  // the second starts the slowest blocks first
        p.EvaluateConstraints(x, g);
        p.EvaluateJacobian(x, jacobian);
        p.EvaluateCostGradient(x, gradient);
      }
      Eigen::VectorXd all(g.size() + jacobian.size() + gradient.size() + 1);
      all << g, jacobian, gradient, p.EvaluateCost(x);
      return all;
    };
    const Eigen::VectorXd one = evaluate(serial.program());
    const Eigen::VectorXd three = evaluate(threaded.program());
    EXPECT_EQ(one, three) << (momentum ? "momentum balance" : "Newton-Euler");
  }
}

// Without exact_hessian the nonlinear blocks have first derivatives only (Ipopt's L-BFGS).
TEST(FullBodyTranscriptionTest, WithoutExactHessianTheProgramHasNone) {
  const multibody::Model model = A1Model();
  FullBodyTranscription t(model, HopTask(2), HopReference(model, 0.08, 0.08), ReducedOptions());
  t.program().Build();
  EXPECT_FALSE(t.program().HasExactHessian());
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
  // Stacked footprints take the larger top, they do not add up.
  const std::vector<PlatformFootprint> two = {{0.0, 0.0, 0.5, 0.3, 0.4}, {0.0, 0.0, 0.2, 0.2, 0.4}};
  EXPECT_NEAR(SmoothTerrainHeight(two, w, g, 0.0, 0.0), 0.4, 1e-9);
  // Far from a box the derivative is finite (zero), not inf/inf.
  using Ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const Ad far_x(100.0, 2, 0), far_y(0.0, 2, 1);
  const Ad far = SmoothTerrainHeight(two, w, g, far_x, far_y);
  EXPECT_TRUE(std::isfinite(far.value()));
  EXPECT_TRUE(far.derivatives().allFinite());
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

// The world position of frame `frame` at knot k of x.
Eigen::Vector3d FramePosition(const FullBodyTranscription& t, const Eigen::VectorXd& x, int k,
                              int frame) {
  multibody::Data data(t.model());
  multibody::ForwardKinematics(t.model(), data, t.Configuration(x, k));
  return multibody::UpdateFramePlacement(t.model(), data, frame).translation();
}

// The worst distance of a held stance foot (in stance over interval k or k − 1) from its contact
// point (plus the foot radius) over all knots, and how many (knot, foot) pairs were held.
double WorstStanceFootError(const FullBodyTranscription& t, const FullBodyReference& ref,
                            const Eigen::VectorXd& x, int* held) {
  const a1::A1Parameters a1;
  double worst = 0.0;
  *held = 0;
  for (int k = 0; k < t.num_knots(); ++k) {
    for (int f = 0; f < 4; ++f) {
      if (!t.InStance(k, f) && !t.InStance(k - 1, f)) continue;
      ++*held;
      const Eigen::Vector3d target =
          ref.contact_points.col(f) + Eigen::Vector3d(0.0, 0.0, a1.foot_radius);
      const int frame = t.model().FrameIndex(ref.feet[f] + "_foot");
      worst = std::max(worst, (FramePosition(t, x, k, frame) - target).norm());
    }
  }
  return worst;
}

// Every entry of x within its variable set's bounds.
void ExpectWithinBounds(const Program& program, const Eigen::VectorXd& x) {
  for (const std::string name : {"fb_q", "fb_v", "fb_tau", "fb_force"}) {
    const VariableSet& set = program.variable_set(name);
    const Eigen::VectorXd values = program.Values(x, name);
    for (int i = 0; i < set.size(); ++i) {
      EXPECT_GE(values[i], set.lower()[i]) << name << " " << i;
      EXPECT_LE(values[i], set.upper()[i]) << name << " " << i;
    }
  }
}

TEST(FullBodyTranscriptionTest, LegInverseKinematicsGuessPutsTheStanceFeetOnTheirContactPoints) {
  const multibody::Model model = A1Model();
  const FullBodyReference ref = HopReference(model, 0.16, 0.16);
  FullBodyOptions options = ReducedOptions();
  options.initial_guess = FullBodyInitialGuess::kLegInverseKinematics;
  FullBodyTranscription t(model, HopTask(3), ref, options);
  Program& program = t.program();
  program.Build();
  const Eigen::VectorXd x = program.InitialValues();
  int held = 0;
  EXPECT_LT(WorstStanceFootError(t, ref, x, &held), 1e-6);
  EXPECT_EQ(held, 4 * 9);  // knots 0..8 of the 8 stance intervals
  ExpectWithinBounds(program, x);
  // The base carries the whole-body COM on the reference at every knot.
  multibody::Data data(model);
  for (int k = 0; k < t.num_knots(); ++k) {
    const Eigen::Vector3d com = multibody::CenterOfMass(model, data, t.Configuration(x, k));
    EXPECT_LT((com - t.knot_data().reference_com[k]).norm(), 1e-6) << "knot " << k;
  }
  // The flight legs reach q_N^d the knot before the pre-landing ones (N − a = 13: their joints
  // are bounded to q_N^d at rest) and move in between.
  const a1::A1Parameters a1;
  const Eigen::VectorXd standing = a1.AllLegs(a1.standing_leg_pose);
  EXPECT_LT((x.segment<12>(t.q_index(12) + 6) - standing).norm(), 1e-12);
  EXPECT_GT((x.segment<12>(t.q_index(10) + 6) - standing).norm(), 1e-2);
  // Velocities are the knots' differences: the integration rows hold at the guess.
  Eigen::VectorXd g(program.num_constraints());
  program.EvaluateConstraints(x, g);
  const int offset = program.ConstraintOffset("fb_integration");
  EXPECT_LT(g.segment(offset, 18 * t.num_intervals()).lpNorm<Eigen::Infinity>(), 1e-9);

  // The joints-at-q_N^d guess leaves the crouched stance feet centimetres off their points.
  options.initial_guess = FullBodyInitialGuess::kFinalJoints;
  FullBodyTranscription old_guess(model, HopTask(3), ref, options);
  old_guess.program().Build();
  EXPECT_GT(WorstStanceFootError(old_guess, ref, old_guess.program().InitialValues(), &held), 0.02);
}

TEST(FullBodyTranscriptionTest, LegInverseKinematicsGuessTakesTheReferenceForces) {
  const multibody::Model model = A1Model();
  FullBodyReference ref = HopReference(model, 0.16, 0.16);
  FullBodyOptions options = ReducedOptions();
  options.initial_guess = FullBodyInitialGuess::kLegInverseKinematics;
  const JumpTask task = HopTask(3);
  EXPECT_TRUE(options.initial_forces_from_reference);  // the default
  // Without forces in the reference: the weight shared by the four stance feet, vertical.
  {
    FullBodyTranscription t(model, task, ref, options);
    t.program().Build();
    const Eigen::VectorXd x = t.program().InitialValues();
    const double share = model.TotalMass() * 9.81 / 4.0;
    EXPECT_NEAR(x[t.force_index(3, 2) + 2], share, 1e-9);
    EXPECT_EQ(x[t.force_index(3, 2)], 0.0);
  }
  // With them and initial_forces_from_reference: each stance force the reference's at the
  // interval's midpoint (held samples). The reference is sampled at 10 ms, the knots 20 ms apart:
  // the forces change every other sample, so that a midpoint on a sample time reads the same force
  // whichever way it rounds.
  for (std::size_t j = 0; j < ref.times.size(); ++j) {
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 4);
    if (ref.times[j] < 0.16) {
      for (int foot = 0; foot < 4; ++foot) {
        f.col(foot) << 2.0 - foot, 1.0 + 0.5 * foot, 25.0 + 2.0 * static_cast<double>(j / 2);
      }
    }
    ref.forces.push_back(f);
  }
  options.initial_forces_from_reference = false;
  {
    // Not asked for: the weight share and no torques still.
    FullBodyTranscription t(model, task, ref, options);
    t.program().Build();
    const Eigen::VectorXd x = t.program().InitialValues();
    EXPECT_NEAR(x[t.force_index(5, 0) + 2], model.TotalMass() * 9.81 / 4.0, 1e-9);
    EXPECT_EQ(t.program().Values(x, "fb_tau").norm(), 0.0);
  }
  options.initial_forces_from_reference = true;
  FullBodyTranscription t(model, task, ref, options);
  Program& program = t.program();
  program.Build();
  const Eigen::VectorXd x = program.InitialValues();
  ExpectWithinBounds(program, x);
  multibody::Data data(model);
  multibody::Matrix6X<double> jacobian(6, model.nv);
  for (int k = 0; k < t.num_intervals(); ++k) {
    const Eigen::Matrix3Xd& expected = ref.SampleForces((k + 0.5) * t.dt());
    multibody::ForwardKinematics(model, data, t.Configuration(x, k));
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(12);
    for (int f = 0; f < 4; ++f) {
      if (t.force_index(k, f) < 0) continue;
      const Eigen::Vector3d force = x.segment<3>(t.force_index(k, f));
      EXPECT_LT((force - expected.col(f)).norm(), 1e-12) << "interval " << k << " foot " << f;
      multibody::FrameJacobian(model, data, model.FrameIndex(ref.feet[f] + "_foot"),
                               multibody::ReferenceFrame::kLocalWorldAligned, jacobian);
      tau -= jacobian.block<3, 12>(0, 6).transpose() * force;
    }
    // τ = −J_legᵀ F through the stance legs (none in the flight: τ = 0 there).
    EXPECT_LT((x.segment<12>(t.tau_index(k)) - tau).norm(), 1e-9) << "interval " << k;
    if (k < 8) {
      EXPECT_GT(tau.norm(), 1.0);
    } else {
      EXPECT_EQ(tau.norm(), 0.0);
    }
  }
  // Interval 5 (0.10 to 0.12 s) reads samples 10 or 11: 25 + 2 · 5 N.
  EXPECT_NEAR(x[t.force_index(5, 0) + 2], 35.0, 1e-12);
}

// The orientation parameterization has no singularity: a reference that turns 720° about the body
// x axis over the flight is followed exactly by δ = 0 and the reference's own angular velocity.
TEST(FullBodyTranscriptionTest, DoubleFlipReferenceIsIntegratedExactly) {
  const multibody::Model model = A1Model();
  FullBodyTranscription t(
      model, HopTask(2), HopReference(model, 0.1, 0.4, Eigen::Vector3d(4 * std::numbers::pi, 0, 0)),
      ReducedOptions());
  const GuessValues guess = ConstraintsAtGuess(t);
  const Eigen::VectorXd& g = guess.g;
  const int offset = t.program().ConstraintOffset("fb_integration");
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
