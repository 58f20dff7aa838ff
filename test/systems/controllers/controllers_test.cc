// The tracking blocks against hand-computed values.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/simulator/simulator.h"
#include "systems/controllers/contact_detector.h"
#include "systems/controllers/joint_pd_controller.h"
#include "systems/controllers/trajectory_interpolator.h"

namespace caper {
namespace {

// A plan for a 2-joint, 1-foot robot with a fixed base: q = joints, v = joint velocities.
opt::JointPlan TwoJointPlan() {
  opt::JointPlan plan;
  plan.dt = 0.01;
  plan.feet = {"foot"};
  plan.q.resize(2, 3);
  plan.q << 0.0, 1.0, 3.0,  //
      0.0, -2.0, -2.0;
  plan.v = Eigen::MatrixXd::Constant(2, 3, 0.5);
  plan.joint_torques.resize(2, 3);
  plan.joint_torques << 1, 2, 3, 4, 5, 6;
  plan.foot_positions = Eigen::MatrixXd::Zero(3, 3);
  plan.foot_positions.row(2) << -0.3, -0.2, -0.25;
  plan.foot_velocities = Eigen::MatrixXd::Ones(3, 3);
  plan.contact_forces = Eigen::MatrixXd::Zero(3, 3);
  plan.posing_time = 0.015;
  return plan;
}

TEST(TrajectoryInterpolator, InterpolatesLinearlyAtItsRateAndHoldsTheEnd) {
  TrajectoryInterpolator interpolator(2, 1);
  Simulator simulator(interpolator);
  Context& context = simulator.get_mutable_context();
  interpolator.get_input_port(0).FixValue(&context, TwoJointPlan());
  const auto& q_des = interpolator.GetOutputPort("q_des");

  simulator.AdvanceTo(0.0051);  // last sample at t = 5 ms: halfway between knots 0 and 1
  EXPECT_TRUE(q_des.EvalVector(context).isApprox(Eigen::Vector2d(0.5, -1.0)));
  EXPECT_TRUE(interpolator.GetOutputPort("tau_des").EvalVector(context).isApprox(
      Eigen::Vector2d(1.5, 4.5)));
  EXPECT_NEAR(interpolator.GetOutputPort("foot_pos_des").EvalVector(context)[2], -0.25, 1e-12);
  EXPECT_EQ(interpolator.GetOutputPort("posing_time").EvalVector(context)[0], 0.015);

  simulator.AdvanceTo(0.0179);  // sampled at 17 ms: 70 % of the way from knot 1 to knot 2
  EXPECT_TRUE(q_des.EvalVector(context).isApprox(Eigen::Vector2d(1.0 + 0.7 * 2.0, -2.0)));

  simulator.AdvanceTo(0.03);  // past the end (20 ms): final angles, zero velocity and torque
  EXPECT_TRUE(q_des.EvalVector(context).isApprox(Eigen::Vector2d(3.0, -2.0)));
  EXPECT_TRUE(interpolator.GetOutputPort("v_des").EvalVector(context).isZero());
  EXPECT_TRUE(interpolator.GetOutputPort("tau_des").EvalVector(context).isZero());
  EXPECT_TRUE(interpolator.GetOutputPort("foot_vel_des").EvalVector(context).isZero());
  EXPECT_NEAR(interpolator.GetOutputPort("foot_pos_des").EvalVector(context)[2], -0.25, 1e-12);
}

TEST(TrajectoryInterpolator, RejectsAPlanOfTheWrongSize) {
  TrajectoryInterpolator interpolator(3, 1);
  Simulator simulator(interpolator);
  interpolator.get_input_port(0).FixValue(&simulator.get_mutable_context(), TwoJointPlan());
  EXPECT_THAT([&] { simulator.AdvanceTo(0.001); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "TrajectoryInterpolator 'trajectory_interpolator': the plan has 2 joints, 1 "
                  "feet and 3 knots; the block expects 3 joints and 1 feet")));
}

TEST(JointPdController, ComputesEquationSix) {
  const JointStateLayout layout = JointStateLayout::FloatingBase(2);
  JointPdController pd(layout, Eigen::Vector2d(300, 400), Eigen::Vector2d(3, 4));
  Simulator simulator(pd);
  Context& context = simulator.get_mutable_context();
  Eigen::VectorXd state = Eigen::VectorXd::Zero(layout.state_size());
  state.segment(7, 2) << 0.1, -0.2;     // joint angles
  state.segment(9 + 6, 2) << 1.0, 2.0;  // joint velocities (v starts at nq = 9)
  pd.GetInputPort("state").FixValue(&context, state);
  pd.GetInputPort("tau_ff").FixValue(&context, Eigen::VectorXd(Eigen::Vector2d(1.0, -1.0)));
  pd.GetInputPort("q_des").FixValue(&context, Eigen::VectorXd(Eigen::Vector2d(0.2, -0.1)));
  pd.GetInputPort("v_des").FixValue(&context, Eigen::VectorXd(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(pd.get_output_port(0).EvalVector(context).isZero());  // before the first tick
  simulator.AdvanceTo(5e-5);
  const Eigen::Vector2d expected(1.0 + 300 * 0.1 + 3 * (0 - 1.0), -1.0 + 400 * 0.1 + 4 * (0 - 2.0));
  EXPECT_TRUE(pd.get_output_port(0).EvalVector(context).isApprox(expected));
  EXPECT_THAT([&] { JointPdController(layout, Eigen::Vector3d::Ones(), Eigen::Vector2d::Ones()); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "JointPdController: 2 joints but gains of sizes 3 (kp) and 2 (kd)"));
}

// Foot 1's normal force: 20 N from t_on to t_off.
class ForceSource final : public LeafSystem {
 public:
  ForceSource(double t_on, double t_off) {
    DeclareVectorOutputPort("forces", 6,
                            [t_on, t_off](const Context& c, Eigen::VectorXd* f) {
                              f->setZero();
                              const double t = c.get_time();
                              if (t >= t_on && t < t_off) (*f)[5] = 20.0;
                            },
                            {DependencyTicket::Time()});
  }
};

struct DetectorRun {
  std::vector<double> mode;  // mode after each 1 ms tick, ticks 0..n-1
  std::vector<double> contact;
};

DetectorRun RunDetector(double t_on, double t_off, double posing_time, int ticks) {
  DiagramBuilder builder;
  auto* forces = builder.AddNamedSystem("forces", std::make_unique<ForceSource>(t_on, t_off));
  auto* detector = builder.AddNamedSystem("detector", std::make_unique<ContactDetector>(2, 8.0));
  builder.Connect(forces->get_output_port(0), detector->get_input_port(0));
  builder.ExportInput(detector->GetInputPort("posing_time"));
  builder.ExportOutput(detector->GetOutputPort("mode"));
  builder.ExportOutput(detector->GetOutputPort("contact"));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  diagram->get_input_port(0).FixValue(&simulator.get_mutable_context(),
                                      Eigen::VectorXd::Constant(1, posing_time));
  DetectorRun run;
  for (int k = 0; k < ticks; ++k) {
    simulator.AdvanceTo(k * 1e-3 + 5e-4);
    run.mode.push_back(diagram->get_output_port(0).EvalVector(simulator.get_context())[0]);
    run.contact.push_back(diagram->get_output_port(1).EvalVector(simulator.get_context())[1]);
  }
  return run;
}

TEST(ContactDetector, SwitchesAtTheFirstTickWithContactAfterPosingAndLatches) {
  // Contact from 4.5 ms to 12 ms; posing at 7 ms: the switch is at the 7 ms tick, and it stays.
  const DetectorRun run = RunDetector(0.0045, 0.012, 0.007, 20);
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(run.mode[k], k >= 7 ? 1.0 : 0.0) << "tick " << k;
    EXPECT_EQ(run.contact[k], (k >= 5 && k < 12) ? 1.0 : 0.0) << "tick " << k;
  }
}

TEST(ContactDetector, NeverSwitchesBeforePosingTime) {
  // Contact from the start; posing at 15 ms: mode stays 0 until the 15 ms tick.
  const DetectorRun run = RunDetector(0.0, 1.0, 0.015, 20);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(run.mode[k], k >= 15 ? 1.0 : 0.0) << "tick " << k;
  // No contact after posing: no switch at all.
  const DetectorRun none = RunDetector(0.0, 0.01, 0.015, 20);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(none.mode[k], 0.0) << "tick " << k;
}

}  // namespace
}  // namespace caper
