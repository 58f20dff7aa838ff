// LandingQpController on fixed inputs: the wrench it asks for, the constraints on its forces,
// the swing-leg PD, the fallback on a failed QP.

#include "systems/controllers/landing_qp_controller.h"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "framework/simulator/simulator.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/rnea.h"
#include "models/multibody/urdf_parser.h"
#include "test/support/a1_model.h"

namespace caper {
namespace {

using test::kA1FootFrames;

using test::A1Model;

// The A1 standing at (0, 0, 0.27), level, legs at (0, 0.9, −1.8); at rest.
Eigen::VectorXd StandingState() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(19 + 18);
  x.head<3>() << 0.0, 0.0, 0.27;
  x[6] = 1.0;
  for (int leg = 0; leg < 4; ++leg) x.segment<3>(7 + 3 * leg) << 0.0, 0.9, -1.8;
  return x;
}

struct Outputs {
  Eigen::VectorXd tau, grf;
  double failures = 0;
};

class LandingQpTest : public ::testing::Test {
 protected:
  void Make(const LandingQpParameters& parameters = {}) {
    controller_ = std::make_unique<LandingQpController>(model_, kA1FootFrames, parameters);
    simulator_ = std::make_unique<Simulator>(*controller_);
  }
  Context& context() { return simulator_->get_mutable_context(); }
  // One tick at t = 0 (or the next one) with these inputs.
  Outputs Tick(const Eigen::VectorXd& state, const Eigen::Vector4d& contact,
               const Eigen::VectorXd& q_des) {
    controller_->GetInputPort("state").FixValue(&context(), state);
    controller_->GetInputPort("contact").FixValue(&context(), Eigen::VectorXd(contact));
    controller_->GetInputPort("q_des").FixValue(&context(), q_des);
    simulator_->AdvanceTo(ticks_ * 1e-3 + 5e-4);
    ++ticks_;
    return {controller_->GetOutputPort("tau").EvalVector(context()),
            controller_->GetOutputPort("grf").EvalVector(context()),
            controller_->GetOutputPort("qp_failures").EvalVector(context())[0]};
  }
  Eigen::VectorXd StandingPose() const { return StandingState().segment(7, 12); }

  // The constraints of the QP on every foot: pyramid and bounds on contact feet, zero elsewhere.
  void ExpectFeasible(const Outputs& run, const Eigen::Vector4d& contact) const {
    const LandingQpParameters& p = controller_->parameters();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d f = run.grf.segment<3>(3 * i);
      if (contact[i] < 0.5) {
        EXPECT_TRUE(f.isZero()) << "swing foot " << i << ": " << f.transpose();
        continue;
      }
      EXPECT_GE(f.z(), p.min_normal_force - 1e-8) << "foot " << i;
      EXPECT_LE(f.z(), p.max_normal_force + 1e-8) << "foot " << i;
      EXPECT_LE(std::abs(f.x()), p.friction_coefficient * f.z() + 1e-8) << "foot " << i;
      EXPECT_LE(std::abs(f.y()), p.friction_coefficient * f.z() + 1e-8) << "foot " << i;
    }
  }

  // Σ f and Σ (p_f − p_c) × f of the commanded forces, at the state's configuration, p_f the
  // contact points (contact_depth below the foot frames, where the plant applies the forces).
  Eigen::Matrix<double, 6, 1> Wrench(const Eigen::VectorXd& state, const Outputs& run) {
    multibody::Data data(model_);
    const Eigen::VectorXd q = state.head(19);
    const Eigen::Vector3d com = multibody::CenterOfMass(model_, data, q);
    multibody::UpdateFramePlacements(model_, data);
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d f = run.grf.segment<3>(3 * i);
      Eigen::Vector3d foot = data.oMf[model_.FrameIndex(kA1FootFrames[i])].translation();
      foot.z() -= controller_->parameters().contact_depth;
      w.head<3>() += f;
      w.tail<3>() += (foot - com).cross(f);
    }
    return w;
  }

  multibody::Model model_ = A1Model();
  std::unique_ptr<LandingQpController> controller_;
  std::unique_ptr<Simulator> simulator_;
  int ticks_ = 0;
};

TEST_F(LandingQpTest, AtTheSetpointTheFeetCarryTheWeightWithNoMoment) {
  Make();
  const Eigen::VectorXd state = StandingState();
  const Eigen::Vector4d all(1, 1, 1, 1);
  const Outputs run = Tick(state, all, StandingPose());
  ExpectFeasible(run, all);
  const double weight = controller_->parameters().mass * 9.81;
  const Eigen::Matrix<double, 6, 1> w = Wrench(state, run);
  EXPECT_NEAR(w[2], weight, 1e-3 * weight);  // α shrinks it by a relative ~1e-4
  EXPECT_LT(w.head<2>().norm(), 1e-3);
  EXPECT_LT(w.tail<3>().norm(), 1e-3);
  EXPECT_EQ(run.failures, 0.0);
  // Stance torques τ = −Jᵀ Rᵀ f + G (R = I here), with the closed-form planar leg Jacobian of
  // the contact point, one foot radius below the foot's centre, and the legs' gravity torques G
  // from RNEA.
  multibody::Data data(model_);
  const Eigen::VectorXd q = state.head(19);
  const Eigen::VectorXd gravity = multibody::ComputeGeneralizedGravity(model_, data, q).tail(12);
  EXPECT_GT(gravity.norm(), 0.5);  // the legs' weight matters
  const double l = 0.2, t = 0.9, c = -1.8;
  const double r = controller_->parameters().contact_depth;
  EXPECT_EQ(r, a1::A1Parameters{}.foot_radius);
  for (int leg = 0; leg < 4; ++leg) {
    Eigen::Matrix3d jacobian;
    const Eigen::Vector3d p(-l * std::sin(t) - l * std::sin(t + c), leg % 2 == 0 ? -0.0838 : 0.0838,
                            -l * std::cos(t) - l * std::cos(t + c) - r);
    jacobian.col(0) = Eigen::Vector3d::UnitX().cross(p);
    jacobian.col(1) << -l * std::cos(t) - l * std::cos(t + c) - r, 0,
        l * std::sin(t) + l * std::sin(t + c);
    jacobian.col(2) << -l * std::cos(t + c) - r, 0, l * std::sin(t + c);
    const Eigen::Vector3d expected =
        -jacobian.transpose() * run.grf.segment<3>(3 * leg) + gravity.segment<3>(3 * leg);
    EXPECT_TRUE(run.tau.segment<3>(3 * leg).isApprox(expected, 1e-10)) << "leg " << leg;
  }
}

TEST_F(LandingQpTest, AsksForTheWrenchOfThePdLaws) {
  Make();
  // Setpoint 3 cm higher: Σ f_z = m (g + K_p,z 0.03); with a 5° roll the moment about x is
  // I_xx K_R,x (−roll) (small angles; level in x and y otherwise).
  LandingSetpoint setpoint = controller_->GetSetpoint(context());
  EXPECT_EQ(setpoint.height, 0.27);
  setpoint.height = 0.30;
  controller_->SetSetpoint(&context(), setpoint);
  Eigen::VectorXd state = StandingState();
  const double roll = 5.0 * M_PI / 180.0;
  state.segment<4>(3) << std::sin(roll / 2), 0, 0, std::cos(roll / 2);
  const Eigen::Vector4d all(1, 1, 1, 1);
  const Outputs run = Tick(state, all, StandingPose());
  ExpectFeasible(run, all);
  const LandingQpParameters& p = controller_->parameters();
  const Eigen::Matrix<double, 6, 1> w = Wrench(state, run);
  const double fz = p.mass * (9.81 + p.kp_position.z() * 0.03);
  EXPECT_NEAR(w[2], fz, 2e-3 * fz);
  // ω̇_des = R K_R (−roll, 0, 0); moment = R I Rᵀ ω̇_des = R I K_R (−roll, 0, 0).
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Vector3d moment =
      rotation * p.inertia * (p.kp_orientation.cwiseProduct(Eigen::Vector3d(-roll, 0, 0)));
  EXPECT_LT((w.tail<3>() - moment).norm(), 0.02 * moment.norm())
      << w.tail<3>().transpose() << " vs " << moment.transpose();
}

TEST_F(LandingQpTest, HorizontalBrakingLeansOnTheVerticalSupport) {
  LandingQpParameters parameters;
  parameters.horizontal_with_vertical = true;
  parameters.horizontal_friction_fraction = 0.5;
  parameters.kp_position.head<2>().setZero();
  parameters.kd_position << 10.0, 10.0, 20.0;
  Make(parameters);
  const double g = 9.81, m = controller_->parameters().mass;
  const Eigen::Vector4d all(1, 1, 1, 1);
  // At the setpoint height, sinking at 0.3 m/s: p̈_des,z = 20 · 0.3, the support g + 6.
  const double support = g + 20.0 * 0.3;
  Eigen::VectorXd state = StandingState();
  state.segment<3>(19) << 0.2, 0.0, -0.3;
  Outputs run = Tick(state, all, StandingPose());
  ExpectFeasible(run, all);
  Eigen::Matrix<double, 6, 1> w = Wrench(state, run);
  EXPECT_NEAR(w[2], m * support, 2e-3 * m * support);
  // Uncapped: −K_d v_x scaled by the support, so f_x / f_z = −K_d v_x / g.
  EXPECT_NEAR(w[0] / w[2], -10.0 * 0.2 / g, 0.02 * 2.0 / g);
  // Fast: capped at half the cone's μ times the support.
  state.segment<3>(19) << 2.0, 0.0, -0.3;
  run = Tick(state, all, StandingPose());
  ExpectFeasible(run, all);
  w = Wrench(state, run);
  const double cap = 0.5 * controller_->parameters().friction_coefficient * support;
  EXPECT_NEAR(w[0], -m * cap, 0.02 * m * cap);
  EXPECT_NEAR(w[2], m * support, 2e-2 * m * support);
}

TEST_F(LandingQpTest, SwingFeetGetNoForceAndArePdHeldAtTheirPosture) {
  LandingQpParameters parameters;
  parameters.swing_kp = 30.0;
  parameters.swing_kd = 2.0;
  Make(parameters);
  Eigen::VectorXd state = StandingState();
  state.tail(12).setConstant(0.5);  // joint velocities
  Eigen::VectorXd q_des = StandingPose();
  q_des.segment<3>(3) << 0.1, 1.0, -1.5;       // FL's posture
  q_des.segment<3>(6) << -0.1, 0.8, -2.0;      // RR's posture
  const Eigen::Vector4d diagonal(1, 0, 0, 1);  // FR and RL down
  const Outputs run = Tick(state, diagonal, q_des);
  ExpectFeasible(run, diagonal);
  // Swing legs: τ = 30 (q_des − q) − 2 q̇, by hand.
  EXPECT_TRUE(run.tau.segment<3>(3).isApprox(
      Eigen::Vector3d(30 * 0.1 - 1.0, 30 * 0.1 - 1.0, 30 * 0.3 - 1.0), 1e-12))
      << run.tau.segment<3>(3).transpose();
  EXPECT_TRUE(run.tau.segment<3>(6).isApprox(
      Eigen::Vector3d(30 * -0.1 - 1.0, 30 * -0.1 - 1.0, 30 * -0.2 - 1.0), 1e-12));
  // Two feet on a diagonal still carry the weight.
  const double weight = controller_->parameters().mass * 9.81;
  EXPECT_NEAR(Wrench(state, run)[2], weight, 0.01 * weight);
  // A single foot works too.
  const Eigen::Vector4d one(0, 0, 1, 0);
  ExpectFeasible(Tick(state, one, q_des), one);
  // No foot: every leg is PD-held, no force.
  const Outputs none = Tick(state, Eigen::Vector4d::Zero(), q_des);
  EXPECT_TRUE(none.grf.isZero());
  EXPECT_TRUE(none.tau.isApprox(30 * (q_des - state.segment(7, 12)) - 2 * state.tail(12)));
}

TEST_F(LandingQpTest, FrictionPyramidBindsUnderALargeSidewaysDemand) {
  Make();
  Eigen::VectorXd state = StandingState();
  state.segment<3>(19) << 3.0, -3.0, -1.0;  // fast sideways and down (base frame = world here)
  const Eigen::Vector4d all(1, 1, 1, 1);
  const Outputs run = Tick(state, all, StandingPose());
  ExpectFeasible(run, all);
  const double mu = controller_->parameters().friction_coefficient;
  int binding = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d f = run.grf.segment<3>(3 * i);
    if (std::abs(std::abs(f.x()) - mu * f.z()) < 1e-6) ++binding;
    EXPECT_LT(f.x(), 0.0);  // braking the forward motion
    EXPECT_GT(f.y(), 0.0);
  }
  EXPECT_GT(binding, 0);
}

TEST_F(LandingQpTest, StaysFiniteUpsideDown) {
  Make();
  Eigen::VectorXd state = StandingState();
  state.segment<4>(3) << 1.0, 0.0, 0.0, 0.0;  // rolled by π
  state.segment<3>(22) << 2.0, -1.0, 0.5;
  const Eigen::Vector4d all(1, 1, 1, 1);
  const Outputs run = Tick(state, all, StandingPose());
  EXPECT_TRUE(run.tau.allFinite());
  EXPECT_TRUE(run.grf.allFinite());
  ExpectFeasible(run, all);
}

TEST_F(LandingQpTest, FallsBackAndCountsWhenTheQpFails) {
  LandingQpParameters parameters;
  parameters.qp_max_iterations = 1;  // too few for a problem with several binding constraints
  Make(parameters);
  Eigen::VectorXd state = StandingState();
  state.segment<3>(19) << 3.0, -3.0, 2.0;
  const Eigen::Vector4d three(1, 1, 1, 0);
  const Outputs first = Tick(state, three, StandingPose());
  EXPECT_EQ(first.failures, 1.0);
  // No earlier forces for this set: gravity sharing, m g / 3 each.
  const double share = controller_->parameters().mass * 9.81 / 3.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(first.grf.segment<3>(3 * i).isApprox(Eigen::Vector3d(0, 0, share)));
  }
  EXPECT_TRUE(first.grf.segment<3>(9).isZero());
  EXPECT_TRUE(first.tau.allFinite());
  // Next tick, same feet: the last forces are kept.
  state.segment<3>(0) << 0.01, 0.0, 0.26;
  const Outputs second = Tick(state, three, StandingPose());
  EXPECT_EQ(second.failures, 2.0);
  EXPECT_TRUE(second.grf.isApprox(first.grf));
}

TEST(LandingQpController, RejectsBadParametersAndModels) {
  const multibody::Model model = A1Model();
  LandingQpParameters bad;
  bad.min_normal_force = 300.0;
  EXPECT_THAT([&] { LandingQpController(model, kA1FootFrames, bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "LandingQpController: need 0 <= min_normal_force <= max_normal_force"));
  bad = {};
  bad.contact_depth = -0.02;
  EXPECT_THAT([&] { LandingQpController(model, kA1FootFrames, bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "LandingQpController: contact_depth must be >= 0"));
  bad = {};
  bad.inertia(0, 1) = 0.5;
  EXPECT_THAT([&] { LandingQpController(model, kA1FootFrames, bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "LandingQpController: inertia must be symmetric positive definite"));
  multibody::UrdfOptions fixed;
  fixed.floating_base = false;
  EXPECT_THAT(
      [&] {
        LandingQpController(multibody::ModelFromUrdfFile(a1::A1UrdfPath(), fixed), kA1FootFrames);
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          "LandingQpController: the model needs a floating base (a free joint with a "
          "quaternion)"));
}

}  // namespace
}  // namespace caper
