// The SRB + kinematics baseline (systems/planners/srb_kinematics_planner.h) on hand-made SRB
// plans of the spin hop's schedule (0.4 s on four legs, 0.2 s flight): what it fills in the joint
// plan, the push-off allowance, and its errors. No optimization runs here.

#include "systems/planners/srb_kinematics_planner.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/configuration.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "systems/controllers/leg_kinematics.h"

namespace caper {
namespace {

const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

opt::JumpTask SpinHop() {
  return opt::LoadTask(std::string(CAPER_SOURCE_DIR) + "/test/data/spin_hop.yaml");
}

multibody::Model A1() { return multibody::ModelFromUrdfFile(a1::A1UrdfPath()); }

// The robot standing at the A1 pose with its COM at (0, 0, 0.27): where its feet are (world).
Eigen::Matrix3Xd StandingFeet(const multibody::Model& model) {
  const a1::A1Parameters a1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q.segment<4>(3) << 0, 0, 0, 1;
  q.tail(12) = a1.AllLegs(a1.standing_leg_pose);
  multibody::Data data(model);
  const Eigen::Vector3d com = multibody::CenterOfMass(model, data, q);
  LegKinematics legs(model, kFeet);
  legs.Update(q);
  Eigen::Matrix3Xd feet(3, 4);
  for (int f = 0; f < 4; ++f) {
    feet.col(f) = Eigen::Vector3d(0, 0, 0.27) - com + legs.hip_position(f) + legs.foot_position(f);
  }
  return feet;
}

// A hand-made SRB plan at 100 Hz: four legs for 0.4 s, then 0.2 s of flight, the body level and
// still but for its COM height `height(t)`, each stance foot pushing with a quarter of the weight.
opt::SrbPlan HandMadePlan(const Eigen::Matrix3Xd& feet,
                          const std::function<double(double)>& height) {
  opt::SrbPlan plan;
  plan.task_name = "spin_hop";
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.phase_names = {"four_legs", "flight"};
  plan.durations = {0.4, 0.2};
  plan.phase_start_times = {0.0, 0.4};
  plan.stance_feet = {plan.feet, {}};
  const int samples = 61;
  plan.position.resize(3, samples);
  plan.velocity = Eigen::Matrix3Xd::Zero(3, samples);
  plan.angular_velocity = Eigen::Matrix3Xd::Zero(3, samples);
  for (int j = 0; j < samples; ++j) {
    const double t = 0.01 * j;
    plan.times.push_back(t);
    plan.position.col(j) = Eigen::Vector3d(0, 0, height(t));
    plan.rotation.push_back(Eigen::Matrix3d::Identity());
    plan.foot_positions.push_back(feet);
    Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, 4);
    if (t < 0.4 - 1e-9) forces.row(2).setConstant(12.45 * 9.81 / 4);
    plan.forces.push_back(forces);
  }
  plan.report.success = true;
  return plan;
}

opt::JointPlan Evaluate(const multibody::Model& model, const opt::JumpTask& task,
                        const opt::SrbPlan& srb) {
  SrbKinematicsPlanner planner(model, task);
  auto context = planner.CreateDefaultContext();
  planner.GetInputPort("srb_plan").FixValue(context.get(), srb);
  return planner.GetOutputPort("joint_plan").Eval<opt::JointPlan>(*context);
}

TEST(SrbKinematicsPlanner, TakesTheTasksKnotStep) {
  const multibody::Model model = A1();
  opt::JumpTask task = SpinHop();
  task.full_body.dt = 0.02;  // the planner's options leave dt at 0: the task's
  const opt::SrbPlan srb = HandMadePlan(StandingFeet(model), [](double) { return 0.25; });
  const opt::JointPlan plan = Evaluate(model, task, srb);
  EXPECT_EQ(plan.dt, 0.02);
  EXPECT_EQ(plan.num_knots(), 31);  // 20 + 10 intervals of the 0.4 s + 0.2 s schedule
}

TEST(SrbKinematicsPlanner, FillsTheJointPlanFromTheSrbPlanByKinematics) {
  const multibody::Model model = A1();
  const opt::JumpTask task = SpinHop();
  const Eigen::Matrix3Xd feet = StandingFeet(model);
  // A crouch and a rise over the stance, within reach.
  const auto height = [](double t) {
    return 0.24 + 0.03 * std::cos(M_PI * std::min(t, 0.4) / 0.4);
  };
  const opt::SrbPlan srb = HandMadePlan(feet, height);
  const opt::JointPlan plan = Evaluate(model, task, srb);

  // The full-body problem's schedule: 40 + 20 intervals at 10 ms, a = 8 pre-landing knots.
  ASSERT_EQ(plan.num_knots(), 61);
  EXPECT_EQ(plan.dt, 0.01);
  EXPECT_EQ(plan.num_joints(), 12);
  EXPECT_EQ(plan.feet, srb.feet);
  EXPECT_NEAR(plan.posing_time, 0.52, 1e-12);
  ASSERT_EQ(plan.v.cols(), 61);
  ASSERT_EQ(plan.foot_positions.rows(), 12);
  ASSERT_EQ(plan.foot_velocities.cols(), 61);

  LegKinematics legs(model, kFeet);
  multibody::Data data(model);
  const a1::A1Parameters a1;
  for (int k = 0; k < plan.num_knots(); ++k) {
    const Eigen::VectorXd q = plan.q.col(k);
    const bool stance = k < 40;
    legs.Update(q);
    for (int f = 0; f < 4; ++f) {
      EXPECT_LT((plan.foot_positions.col(k).segment<3>(3 * f) - legs.foot_position(f)).norm(),
                1e-12);
      if (stance) {
        // The foot on its contact point, the COM on the SRB's, τ = −Jᵀ Rᵀ f.
        const Eigen::Vector3d world = q.head<3>() + legs.hip_position(f) + legs.foot_position(f);
        EXPECT_LT((world - feet.col(f)).norm(), 1e-3) << "knot " << k << " foot " << f;
        const Eigen::Vector3d force = srb.forces[0].col(f);
        const Eigen::Vector3d tau = -legs.jacobian(f).transpose() * force;
        for (int j = 0; j < 3; ++j) {
          EXPECT_NEAR(plan.joint_torques(legs.leg_joints(f)[j], k), tau[j], 1e-9);
        }
        EXPECT_EQ(plan.contact_forces.col(k).segment<3>(3 * f), force);
      } else {
        EXPECT_EQ(plan.contact_forces.col(k).segment<3>(3 * f).norm(), 0.0);
        for (const int j : legs.leg_joints(f)) EXPECT_EQ(plan.joint_torques(j, k), 0.0);
      }
    }
    if (stance) {
      EXPECT_LT((multibody::CenterOfMass(model, data, q) - srb.SampleAt(0.01 * k).position).norm(),
                1e-3)
          << "knot " << k;
    }
    for (int i = 7; i < model.nq; ++i) {
      EXPECT_GE(q[i], model.lower_position_limit[i]);
      EXPECT_LE(q[i], model.upper_position_limit[i]);
    }
    // Backward differences, within the speed limits.
    if (k > 0) {
      const Eigen::VectorXd v = multibody::Difference(model, plan.q.col(k - 1), q) / plan.dt;
      EXPECT_LT((plan.v.col(k) - v).lpNorm<Eigen::Infinity>(), 1e-9) << "knot " << k;
      EXPECT_LE(plan.v.col(k).tail(12).cwiseAbs().maxCoeff(), a1.max_joint_speed);
    }
  }
  EXPECT_EQ(plan.v.col(0).norm(), 0.0);
  // Flight legs: at the landing posture from the posing time on (before Remark 4 moves the feet,
  // which the standing body's zero velocity leaves where they are).
  EXPECT_LT((plan.q.col(60).tail(12) - a1.AllLegs(a1.standing_leg_pose)).norm(), 1e-9);
}

TEST(SrbKinematicsPlanner, APushOffPastTheLegsReachIsAnEarlyLiftOffElsewhereAnError) {
  const multibody::Model model = A1();
  const opt::JumpTask task = SpinHop();
  const Eigen::Matrix3Xd feet = StandingFeet(model);
  // The COM rising 13 cm over the last 0.1 s of stance: the legs reach their full extension in
  // its last knots.
  const auto rise = [](double start) {
    return [start](double t) { return 0.27 + 1.3 * std::clamp(t - start, 0.0, 0.1); };
  };
  SrbKinematicsReport report;
  const opt::JointPlan plan =
      PlanSrbKinematics(model, task, HandMadePlan(feet, rise(0.3)), {}, "baseline", &report);
  EXPECT_EQ(plan.num_knots(), 61);
  EXPECT_GT(report.early_lift_off_knots, 0);
  EXPECT_GT(report.max_lift_off_deficit_m, 1e-3);
  EXPECT_THAT(report.worst, ::testing::MatchesRegex("foot (FR|FL|RR|RL) at knot 3[5-9] .*"));

  // The same rise 0.1 s earlier leaves the feet out of reach well before lift-off.
  EXPECT_THAT(
      [&] { PlanSrbKinematics(model, task, HandMadePlan(feet, rise(0.2)), {}, "baseline"); },
      ::testing::ThrowsMessage<std::runtime_error>(::testing::MatchesRegex(
          "SrbKinematicsPlanner 'baseline': task 'spin_hop': knot (2[0-9]|3[0-4]) .*out of "
          "reach.*")));
}

// The error a stance foot out of reach gives, pinned: block, task, knot and time, foot, distance,
// and the joint at its limit.
TEST(SrbKinematicsPlanner, AStanceFootOutOfReachNamesTheBlockKnotFootAndJoint) {
  const multibody::Model model = A1();
  const opt::JumpTask task = SpinHop();
  Eigen::Matrix3Xd feet = StandingFeet(model);
  feet(0, 0) += 0.3;  // FR, 30 cm ahead of its hip
  const opt::SrbPlan srb = HandMadePlan(feet, [](double) { return 0.27; });
  try {
    Evaluate(model, task, srb);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(),
                ::testing::MatchesRegex(
                    "SrbKinematicsPlanner 'srb_kinematics_planner': task 'spin_hop': knot 0 \\(t = "
                    "0\\.000 s\\): stance foot FR is out of reach, 0\\.[0-9]{3} m from its contact "
                    "point \\(FR_calf_joint at its limit -0\\.916 rad\\)"));
  }
}

TEST(SrbKinematicsPlanner, RefusesAFailedOrMismatchedSrbPlanNamingThePort) {
  const multibody::Model model = A1();
  const opt::JumpTask task = SpinHop();
  opt::SrbPlan srb = HandMadePlan(StandingFeet(model), [](double) { return 0.27; });
  srb.report.success = false;
  srb.report.backend_status = "Infeasible_Problem_Detected";
  EXPECT_THAT([&] { Evaluate(model, task, srb); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "SrbKinematicsPlanner 'srb_kinematics_planner': task 'spin_hop': input port "
                  "'srb_plan': the SRB plan failed (Infeasible_Problem_Detected)")));
  srb.report.success = true;
  srb.feet = {"FL", "FR", "RR", "RL"};
  EXPECT_THAT([&] { Evaluate(model, task, srb); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("input port 'srb_plan': foot 0 is 'FL'")));
}

}  // namespace
}  // namespace caper
