#include "optimization/full_body/solve_full_body.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "models/a1/a1_parameters.h"
#include "models/multibody/kinematics.h"
#include "optimization/full_body/plan_physics.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

using testing::A1Model;
using testing::HopReference;
using testing::HopTask;

FullBodyOptions ReducedSolveOptions() {
  FullBodyOptions options;
  options.dt = 0.02;
  // The hand-made hop reference ends at the take-off COM height with the joints at the standing
  // pose, which no flight reaches within the 2 cm final-COM box (an SRB plan's touchdown pose
  // does): the final base pose is left to the terminal cost here.
  options.final_com_tolerance = -1.0;
  return options;
}

// A reduced problem (dt = 20 ms, 16 intervals): a vertical hop, about 100 Ipopt iterations and
// a few seconds from the leg-IK initial guess, so a default test. The optimized trajectory
// satisfies (4), the integration, and every limit to 1e-6.
TEST(FullBodySolveTest, VerticalHopSatisfiesDynamicsAndLimits) {
  const multibody::Model model = A1Model();
  const JumpTask task = HopTask(3);
  FullBodyOptions options = ReducedSolveOptions();
  const FullBodyResult result =
      SolveFullBody(model, task, HopReference(model, 0.16, 0.16), options);
  ASSERT_TRUE(result.ok()) << ToString(result.solver.status) << " " << result.solver.backend_status
                           << " viol " << result.solver.max_constraint_violation;
  EXPECT_LE(result.solver.max_constraint_violation, 1e-6);
  EXPECT_LE(result.max_dynamics_residual, 1e-6);
  const JointPlan& plan = result.plan;
  ASSERT_EQ(plan.num_knots(), 17);
  const a1::A1Parameters a1;
  const double tol = 1e-6;
  for (int k = 0; k < plan.num_knots(); ++k) {
    for (int j = 0; j < 12; ++j) {
      const a1::JointRange& range = a1.JointRangeOf(j % 3);
      EXPECT_GE(plan.q(7 + j, k), range.lower - tol);
      EXPECT_LE(plan.q(7 + j, k), range.upper + tol);
      EXPECT_LE(std::abs(plan.v(6 + j, k)), a1.max_joint_speed + tol);
      EXPECT_LE(std::abs(plan.joint_torques(j, k)), a1.max_joint_torque + tol);
    }
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d force = plan.contact_forces.col(k).segment<3>(3 * f);
      if (k < 8) {
        EXPECT_GE(force.z(), task.full_body.min_normal_force - tol);
        EXPECT_LE(std::abs(force.x()), task.friction * force.z() + tol);
        EXPECT_LE(std::abs(force.y()), task.friction * force.z() + tol);
      } else {
        EXPECT_EQ(force.norm(), 0.0);
      }
    }
  }
  EXPECT_LT(plan.v.col(0).norm(), tol);
  // Pre-landing: joints at q_N^d and at rest over the last a = 3 knots.
  const Eigen::VectorXd standing = a1.AllLegs(a1.standing_leg_pose);
  for (int k = plan.num_knots() - 4; k < plan.num_knots(); ++k) {
    EXPECT_LT((plan.q.col(k).tail(12) - standing).norm(), tol);
    EXPECT_LT(plan.v.col(k).tail(12).norm(), tol);
  }
  EXPECT_NEAR(plan.posing_time, 13 * 0.02, 1e-12);
  // It jumps: the base rises clearly above its start during the flight.
  EXPECT_GT(plan.q.row(2).maxCoeff() - plan.q(2, 0), 0.05);
  std::printf("hop: %d iterations, %.2f s (constraint values %.2f s, Jacobians %.2f s, %d calls)\n",
              result.solver.iterations, result.solver.wall_time_s, result.evaluation.value_s,
              result.evaluation.derivative_s, result.evaluation.derivative_calls);
}

// full_body.phase_dt: the same hop with its stance at 10 ms and its flight at 20 ms. The solution
// satisfies (4) and the integration at each interval's own step (MaxDynamicsResidual recomputes
// them knot by knot), and the plan comes on the 10 ms grid within the limits.
TEST(FullBodySolveTest, HopWithKnotStepsPerPhaseSatisfiesDynamicsAndLimits) {
  const multibody::Model model = A1Model();
  JumpTask task = HopTask(3);
  task.full_body.dt = 0.01;
  task.full_body.phase_dt = {{"flight", 0.02}};
  FullBodyOptions options = ReducedSolveOptions();
  options.dt = 0.0;  // the task's steps
  const FullBodyResult result =
      SolveFullBody(model, task, HopReference(model, 0.16, 0.16), options);
  ASSERT_TRUE(result.ok()) << ToString(result.solver.status) << " " << result.solver.backend_status
                           << " viol " << result.solver.max_constraint_violation;
  EXPECT_EQ(result.num_knots, 16 + 8 + 1);
  EXPECT_LE(result.solver.max_constraint_violation, 1e-6);
  EXPECT_LE(result.max_dynamics_residual, 1e-6);
  const JointPlan& plan = result.plan;
  EXPECT_EQ(plan.dt, 0.01);
  ASSERT_EQ(plan.num_knots(), 16 + 2 * 8 + 1);
  EXPECT_NEAR(plan.posing_time, 0.16 + 5 * 0.02, 1e-12);  // knot N − 3
  const a1::A1Parameters a1;
  const double tol = 1e-6;
  EXPECT_LE(plan.joint_torques.cwiseAbs().maxCoeff(), a1.max_joint_torque + tol);
  EXPECT_LE(plan.v.bottomRows(12).cwiseAbs().maxCoeff(), a1.max_joint_speed + tol);
  EXPECT_GT(plan.q.row(2).maxCoeff() - plan.q(2, 0), 0.05);
}

// The largest slip of a stance foot's contact point over the plan's intervals (m/s): the calf's
// material point at the sphere's lowest point at knot k, carried by the calf to knot k + 1,
// against where it was. Only intervals with the foot pushing at both ends count.
double MaxContactSlip(const multibody::Model& model, const JointPlan& plan, double radius) {
  multibody::Data data(model);
  double worst = 0.0;
  for (int k = 0; k + 1 < plan.num_knots(); ++k) {
    std::array<Eigen::Vector3d, 4> point{};
    std::array<Eigen::Matrix3d, 4> rotation{};
    for (int step = 0; step < 2; ++step) {
      multibody::ForwardKinematics(model, data, Eigen::VectorXd(plan.q.col(k + step)));
      multibody::UpdateFramePlacements(model, data);
      for (int f = 0; f < 4; ++f) {
        if (plan.contact_forces.col(k).segment<3>(3 * f).isZero(0.0) ||
            plan.contact_forces.col(k + 1).segment<3>(3 * f).isZero(0.0)) {
          continue;
        }
        const multibody::SE3& foot = data.oMf[model.FrameIndex(plan.feet[f] + "_foot")];
        if (step == 0) {
          point[f] = foot.translation() - radius * Eigen::Vector3d::UnitZ();
          rotation[f] = foot.rotation();
        } else {
          const Eigen::Vector3d carried =
              foot.translation() +
              foot.rotation() * rotation[f].transpose() * (-radius * Eigen::Vector3d::UnitZ());
          worst = std::max(worst, (carried - point[f]).norm() / plan.dt);
        }
      }
    }
  }
  return worst;
}

// Stance feet roll: the foot sphere's contact point does not slide (the plant's friction acts on
// its velocity), where a centre held in place slides it by r·ω. A hop that pushes forward and
// sideways, so the calves turn in stance.
TEST(FullBodySolveTest, StanceFeetRollWithoutSlipping) {
  const multibody::Model model = A1Model();
  const JumpTask task = HopTask(3);
  FullBodyOptions options = ReducedSolveOptions();
  const FullBodyReference reference =
      HopReference(model, 0.16, 0.2, Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d(0.1, -0.05, 0.0));
  const double radius = a1::A1Parameters{}.foot_radius;
  double slip[2] = {0.0, 0.0};
  for (const bool rolling : {true, false}) {
    options.rolling_feet = rolling;
    const FullBodyResult result = SolveFullBody(model, task, reference, options);
    ASSERT_TRUE(result.ok()) << ToString(result.solver.status);
    slip[rolling ? 0 : 1] = MaxContactSlip(model, result.plan, radius);
  }
  std::printf("contact slip: rolling %.4f m/s, centre held %.4f m/s\n", slip[0], slip[1]);
  EXPECT_LT(slip[0], 0.2 * slip[1]);
}

// The momentum transcription's flight obeys physics, checked from the plan with the multibody
// model (CheckPlanPhysics, not the transcription's residuals): a hop forward that pitches in
// flight, its legs swinging to the landing posture. The flight's angular momentum is constant and
// its COM on gravity's parabola within the bounds; with the COM's trapezoid step
// (FullBodyOptions::com_step) the parabola is exact. Its stance follows the planned forces'
// moments about the plant's contact points; forces planned at the foot centres do not, nor do
// the Newton-Euler base rows keep the flight's angular momentum on the same hop.
TEST(FullBodySolveTest, MomentumTranscriptionFlightIsBallistic) {
  const multibody::Model model = A1Model();
  const JumpTask task = HopTask(3);
  FullBodyOptions options = ReducedSolveOptions();
  options.world_frame_step = true;
  options.base_dynamics = FullBodyBaseDynamics::kMomentumBalance;
  const FullBodyReference reference =
      HopReference(model, 0.16, 0.2, Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d(0.1, 0.0, 0.0));
  for (const bool com_step : {false, true}) {
    options.com_step = com_step;
    const FullBodyResult result = SolveFullBody(model, task, reference, options);
    ASSERT_TRUE(result.ok()) << ToString(result.solver.status);
    EXPECT_LE(result.max_dynamics_residual, 1e-6);
    const PlanPhysics physics =
        CheckPlanPhysics(model, result.plan, testing::A1PlanContacts(result.plan));
    ASSERT_EQ(physics.flights.size(), 1u);
    std::printf("com_step %d: vertical %.2e, horizontal %.3f m/s^2, drift %.2e, stance %.3f\n",
                com_step, physics.max_vertical_error, physics.max_horizontal_acceleration,
                physics.max_angular_momentum_drift, physics.max_stance_force_error);
    EXPECT_TRUE(physics.ok);
    EXPECT_LT(physics.max_angular_momentum_drift, 1e-6);
    EXPECT_LT(physics.max_stance_angular_error, 1e-6);
    if (com_step) {
      EXPECT_LT(physics.max_vertical_error, 1e-6);
      EXPECT_LT(physics.max_horizontal_acceleration, 1e-6);
    }
  }
  // Forces planned at the foot spheres' centres: the plant's contact points are one radius
  // lower, and the hop's forward and sideways push turns the body about them.
  options.com_step = false;
  options.contact_below_foot = false;
  const FullBodyResult at_centres = SolveFullBody(model, task, reference, options);
  ASSERT_TRUE(at_centres.ok()) << ToString(at_centres.solver.status);
  EXPECT_GT(CheckPlanPhysics(model, at_centres.plan, testing::A1PlanContacts(at_centres.plan))
                .max_stance_angular_error,
            PlanPhysicsBounds{}.stance_angular_error);
  options = ReducedSolveOptions();
  const FullBodyResult newton_euler = SolveFullBody(model, task, reference, options);
  ASSERT_TRUE(newton_euler.ok()) << ToString(newton_euler.solver.status);
  EXPECT_GT(CheckPlanPhysics(model, newton_euler.plan, testing::A1PlanContacts(newton_euler.plan))
                .max_angular_momentum_drift,
            PlanPhysicsBounds{}.angular_momentum_drift);
}

}  // namespace
}  // namespace caper::opt
