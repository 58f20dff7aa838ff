#include "systems/pipeline/jump_pipeline.h"

#include <cmath>

#include <gtest/gtest.h>

#include "framework/primitives/constant_value_source.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/centroidal.h"
#include "optimization/full_body/full_body_reference.h"
#include "optimization/full_body/plan_physics.h"
#include "systems/controllers/leg_kinematics.h"
#include "systems/pipeline/jump_simulation.h"
#include "systems/planners/full_body_planner.h"
#include "systems/plant/a1_plant.h"
#include "test/support/a1_model.h"

namespace caper {
namespace {

using test::kA1FootFrames;

// A plan that holds q0 at rest for `knots` knots (the controllers' references are the posture).
opt::JointPlan HoldPlan(const multibody::Model& model, const Eigen::VectorXd& q0, int knots) {
  opt::JointPlan plan;
  plan.task = "hold";
  plan.dt = 0.01;
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.q = q0.replicate(1, knots);
  plan.v = Eigen::MatrixXd::Zero(18, knots);
  plan.joint_torques = Eigen::MatrixXd::Zero(12, knots);
  LegKinematics legs(model, kA1FootFrames);
  legs.Update(q0);
  plan.foot_positions.resize(12, knots);
  for (int f = 0; f < 4; ++f) {
    plan.foot_positions.block(3 * f, 0, 3, knots) = legs.foot_position(f).replicate(1, knots);
  }
  plan.foot_velocities = Eigen::MatrixXd::Zero(12, knots);
  plan.contact_forces = Eigen::MatrixXd::Zero(12, knots);
  plan.posing_time = 0.0;
  return plan;
}

opt::JumpTask StandTask() {
  opt::JumpTask task;
  task.name = "stand";
  task.start_position = Eigen::Vector3d(0.0, 0.0, 0.27);
  task.target_position = task.start_position;
  return task;
}

TEST(FullBodyReferenceTest, FromSrbPlanMapsTheScheduleAndLowersTheFeet) {
  opt::SrbPlan plan;
  plan.task_name = "t";
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.durations = {0.4, 0.2, 0.3};
  plan.stance_feet = {{"FR", "FL", "RR", "RL"}, {"RR", "RL"}, {}};
  plan.times = {0.0, 0.9};
  plan.position = Eigen::Matrix3Xd::Random(3, 2);
  plan.rotation = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  Eigen::Matrix3Xd feet = Eigen::Matrix3Xd::Random(3, 4);
  plan.foot_positions = {feet, feet};
  plan.report.success = true;
  const opt::FullBodyReference ref = opt::FullBodyReference::FromSrbPlan(plan, 0.02);
  ASSERT_EQ(ref.stance.size(), 3u);
  EXPECT_EQ(ref.stance[1], (std::vector<int>{2, 3}));
  EXPECT_TRUE(ref.stance[2].empty());
  EXPECT_EQ(ref.durations, plan.durations);
  EXPECT_DOUBLE_EQ(ref.contact_points(2, 1), feet(2, 1) - 0.02);
  EXPECT_DOUBLE_EQ(ref.contact_points(0, 3), feet(0, 3));
  EXPECT_NO_THROW(ref.Validate());

  plan.report.success = false;
  plan.report.backend_status = "Ipopt: Infeasible_Problem_Detected";
  try {
    opt::FullBodyReference::FromSrbPlan(plan, 0.02);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "FullBodyReference::FromSrbPlan: task 't': the SRB plan did not solve (Ipopt: "
                 "Infeasible_Problem_Detected)");
  }
}

TEST(ApplyLandingExtensionTest, FeetMoveAlongTheImpactVelocityAndJointsFollow) {
  const auto plant = MakeA1Plant();
  const multibody::Model& model = plant->model();
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  opt::JointPlan plan = HoldPlan(model, q0, 21);
  plan.posing_time = 0.1;                       // knot 10
  plan.v.col(20).head<3>() << 2.0, -1.0, -3.0;  // base frame = world (level trunk)
  const opt::JointPlan before = plan;
  FullBodyPlannerOptions options;
  options.landing_extension_time = 0.02;
  options.max_landing_extension = 0.03;
  ApplyLandingExtension(model, options, &plan);
  // Horizontal velocity (2, -1) · 0.02 s = (0.04, -0.02), |.| = 0.0447 > 0.03: scaled to 0.03.
  const Eigen::Vector3d expected = Eigen::Vector3d(2.0, -1.0, 0.0).normalized() * 0.03;
  LegKinematics legs(model, kA1FootFrames);
  for (int k = 0; k < 21; ++k) {
    const double s = k < 10 ? 0.0 : std::min(1.0, (k - 10 + 1) / 5.5);
    legs.Update(plan.q.col(k));
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d want = before.foot_positions.col(k).segment<3>(3 * f) + s * expected;
      EXPECT_LT((plan.foot_positions.col(k).segment<3>(3 * f) - want).norm(), 1e-9)
          << "knot " << k << " foot " << f;
      EXPECT_LT((legs.foot_position(f) - want).norm(), 1e-9) << "knot " << k << " foot " << f;
    }
  }
  EXPECT_EQ(plan.q.col(9), before.q.col(9));

  opt::JointPlan unchanged = before;
  options.landing_extension_time = 0.0;
  ApplyLandingExtension(model, options, &unchanged);
  EXPECT_EQ(unchanged.q, before.q);
}

// A rigid flight (joints still, trunk level, the COM on gravity's parabola) obeys physics; the
// landing extension moves its legs from T_posing on, and the trunk answers them: the COM stays on
// the parabola at every knot, the centroidal momentum stays what it was, the joint rates are the
// edit's differences, and the base has moved against the feet.
TEST(ApplyLandingExtensionTest, TheTrunkAnswersTheLegsSoTheFlightStaysBallistic) {
  const auto plant = MakeA1Plant();
  const multibody::Model& model = plant->model();
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.3);
  opt::JointPlan plan = HoldPlan(model, q0, 21);
  plan.posing_time = 0.1;
  const Eigen::Vector3d v0(1.5, -0.5, 1.0);
  for (int k = 0; k < plan.num_knots(); ++k) {
    const double t = k * plan.dt;
    plan.q.col(k).head<3>() = q0.head<3>() + v0 * t + 0.5 * t * t * model.gravity;
    plan.v.col(k).head<3>() = v0 + t * model.gravity;  // base frame = world (level trunk)
  }
  const opt::PlanContactPoints contacts{kA1FootFrames, a1.foot_radius};
  ASSERT_TRUE(opt::CheckPlanPhysics(model, plan, contacts).ok);
  const opt::JointPlan before = plan;
  FullBodyPlannerOptions options;
  options.landing_extension_time = 0.03;
  options.max_landing_extension = 0.06;
  ApplyLandingExtension(model, options, &plan);

  const opt::PlanPhysics physics = opt::CheckPlanPhysics(model, plan, contacts);
  EXPECT_TRUE(physics.ok);
  EXPECT_LT(physics.max_vertical_error, 1e-9);
  EXPECT_LT(physics.max_horizontal_acceleration, 1e-6);
  multibody::Data data(model);
  for (int k = 0; k < plan.num_knots(); ++k) {
    const multibody::Vector6<double> h_before =
        multibody::CentroidalMomentum(model, data, before.q.col(k), before.v.col(k));
    const Eigen::Vector3d com_before = data.com;
    const multibody::Vector6<double> h_after =
        multibody::CentroidalMomentum(model, data, plan.q.col(k), plan.v.col(k));
    EXPECT_LT((data.com - com_before).norm(), 1e-12) << "knot " << k;
    EXPECT_LT((h_after - h_before).norm(), 1e-9) << "knot " << k;
    if (k > 10) {
      const Eigen::VectorXd rates = (plan.q.col(k).tail(12) - plan.q.col(k - 1).tail(12)) / plan.dt;
      EXPECT_LT((plan.v.col(k).tail(12) - rates).norm(), 1e-12) << "knot " << k;
    }
  }
  // The feet swing forward (along the horizontal velocity), the trunk back.
  const Eigen::Vector3d shift = plan.q.col(20).head<3>() - before.q.col(20).head<3>();
  EXPECT_LT(shift.head<2>().dot(v0.head<2>()), -1e-3 * v0.head<2>().norm());
  EXPECT_GT((plan.v.col(15).tail(12)).norm(), 0.1);  // the ramp moves the joints
  EXPECT_THROW(KeepFlightMomentum(model, kA1FootFrames, before, 0, &plan), std::invalid_argument);
  // A knot in stance (a contact force on it) keeps its base: the feet place it.
  opt::JointPlan stance = before;
  stance.contact_forces(2, 12) = 50.0;
  opt::JointPlan edited = stance;
  ApplyLandingExtension(model, options, &edited);
  EXPECT_EQ(edited.q.col(12).head<7>(), stance.q.col(12).head<7>());
  EXPECT_NE(edited.q.col(13).head<3>(), stance.q.col(13).head<3>());
}

// The whole Fig. 2 loop on a plan that only holds the standing posture: the detector hands over
// to the landing QP at once (T_posing = 0, feet loaded), which keeps the A1 standing at the
// target; the success criteria and logs are those of a real jump.
TEST(SimulateJumpTest, HoldingPlanStandsAtTheTargetAndLogsEveryMillisecond) {
  const auto plant = MakeA1Plant();
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  opt::JumpTask task = StandTask();
  multibody::Data data(plant->model());
  task.start_position = multibody::CenterOfMass(plant->model(), data, q0);
  task.target_position = task.start_position;
  const opt::JointPlan plan = HoldPlan(plant->model(), q0, 31);
  JumpSimulationOptions options;
  options.settle_time = 0.5;
  const JumpSimulationResult r = SimulateJump(task, opt::SrbPlan{}, plan, options);
  EXPECT_TRUE(r.outcome.success) << r.outcome.failure;
  // The detector switches at its first tick (t = 0); the monitor sees it after the first step.
  EXPECT_GE(r.outcome.touchdown_time_s, 0.0);
  EXPECT_LE(r.outcome.touchdown_time_s, 1e-3);
  EXPECT_LT(r.outcome.final_position_error_m, 0.02);
  EXPECT_LT(r.outcome.max_tilt_after_landing_deg, 2.0);
  EXPECT_FALSE(r.outcome.body_contact);
  const int samples = r.logs.state.num_samples();
  EXPECT_NEAR(samples, 501, 2);
  EXPECT_EQ(r.logs.tau.num_samples(), samples);
  EXPECT_EQ(r.logs.mode.values()(0, samples - 1), 1.0);
  EXPECT_NEAR(r.logs.state.time(1) - r.logs.state.time(0), 1e-3, 1e-12);
}

TEST(SimulateJumpTest, ATargetElsewhereIsAFailureNamingTheError) {
  const auto plant = MakeA1Plant();
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  opt::JumpTask task = StandTask();
  task.target_position.x() += 0.5;  // the robot stands still: 0.5 m short
  JumpSimulationOptions options;
  options.settle_time = 0.2;
  const JumpSimulationResult r =
      SimulateJump(task, opt::SrbPlan{}, HoldPlan(plant->model(), q0, 11), options);
  EXPECT_FALSE(r.outcome.success);
  EXPECT_NE(r.outcome.failure.find("from the target"), std::string::npos) << r.outcome.failure;
}

TEST(JumpPipelineTest, AReplacementWithoutThePortsIsNamed) {
  DiagramBuilder builder("pipeline");
  JumpPipelineBlocks blocks;
  blocks.full_body_planner =
      std::make_unique<ConstantValueSource<opt::JointPlan>>(opt::JointPlan{}, "plan");
  try {
    AddJumpPipeline(&builder, StandTask(), std::move(blocks));
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("joint_plan"), std::string::npos) << e.what();
  }
}

TEST(JumpPipelineTest, TheRatesAndTheLandingOptionsAreUsedAsGiven) {
  DiagramBuilder builder("pipeline");
  JumpPipelineBlocks blocks;
  blocks.srb_planner =
      std::make_unique<ConstantValueSource<opt::SrbPlan>>(opt::SrbPlan{}, "srb_plan");
  blocks.full_body_planner =
      std::make_unique<ConstantValueSource<opt::JointPlan>>(opt::JointPlan{}, "joint_plan");
  JumpPipelineOptions options;
  options.interpolator_period = 2e-3;
  options.cartesian_pd_period = 2e-3;
  options.joint_pd_period = 5e-4;
  options.detector_period = 4e-3;
  options.landing_period = 4e-3;
  options.landing.hold_touchdown_position = false;
  const JumpPipeline p = AddJumpPipeline(&builder, StandTask(), std::move(blocks), options);
  const auto period_ns = [](const System* system) {
    return dynamic_cast<const LeafSystem&>(*system).periodic_events().at(0).period_ns;
  };
  EXPECT_EQ(period_ns(p.interpolator), 2'000'000);
  EXPECT_EQ(period_ns(p.cartesian_pd), 2'000'000);
  EXPECT_EQ(period_ns(p.joint_pd), 500'000);
  EXPECT_EQ(period_ns(p.detector), 4'000'000);
  EXPECT_EQ(period_ns(p.landing_controller), 4'000'000);
  const auto& landing = dynamic_cast<const LandingQpController&>(*p.landing_controller);
  EXPECT_FALSE(landing.parameters().hold_touchdown_position);
  EXPECT_TRUE(JumpPipelineOptions{}.landing.hold_touchdown_position);  // the pipeline's default
}

}  // namespace
}  // namespace caper
