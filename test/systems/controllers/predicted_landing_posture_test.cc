// PredictedLandingPosture against the touchdown it should predict: a flight as planned keeps the
// plan's posture; a velocity error shifts every foot by the gain times the error (clamped); a
// tilted body gets its feet where the plan has them relative to the COM; before T_posing nothing
// changes and a touchdown freezes the correction.

#include "systems/controllers/predicted_landing_posture.h"

#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "framework/simulator/simulator.h"
#include "models/multibody/center_of_mass.h"
#include "systems/controllers/leg_kinematics.h"
#include "test/support/a1_model.h"

namespace caper {
namespace {

using test::A1Model;
using test::kA1FootFrames;

constexpr int kNq = 19, kNv = 18, kNj = 12;

// A landing posture: trunk level at 0.3 m, every leg at (0, 0.9, −1.8).
Eigen::VectorXd LandingConfiguration() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kNq);
  q.head<3>() << 0.1, -0.2, 0.3;
  q[6] = 1.0;  // identity quaternion (x, y, z, w)
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(7 + 3 * leg) << 0.0, 0.9, -1.8;
  return q;
}

// A two-knot plan whose touchdown is `q` moving with base velocity `velocity` (world = base).
opt::JointPlan TouchdownPlan(const Eigen::VectorXd& q, const Eigen::Vector3d& velocity,
                             double posing_time) {
  opt::JointPlan plan;
  plan.dt = 0.01;
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.q = q.replicate(1, 2);
  plan.v = Eigen::MatrixXd::Zero(kNv, 2);
  plan.v.topRows<3>().colwise() = velocity;
  plan.joint_torques = Eigen::MatrixXd::Zero(kNj, 2);
  plan.foot_positions = Eigen::MatrixXd::Zero(12, 2);
  plan.foot_velocities = Eigen::MatrixXd::Zero(12, 2);
  plan.contact_forces = Eigen::MatrixXd::Zero(12, 2);
  plan.posing_time = posing_time;
  return plan;
}

class PredictedLandingPostureTest : public ::testing::Test {
 protected:
  void Build(const PredictedLandingPostureParameters& parameters, double posing_time = 0.0) {
    block_ = std::make_unique<PredictedLandingPosture>(model_, kA1FootFrames, parameters);
    simulator_ = std::make_unique<Simulator>(*block_);
    plan_ = TouchdownPlan(LandingConfiguration(), plan_velocity_, posing_time);
    block_->GetInputPort("joint_plan").FixValue(&context(), plan_);
    q_des_ = LandingConfiguration().tail(kNj);
    foot_pos_des_ = Eigen::VectorXd::LinSpaced(12, -0.3, 0.2);
    block_->GetInputPort("q_des").FixValue(&context(), q_des_);
    block_->GetInputPort("foot_pos_des").FixValue(&context(), foot_pos_des_);
    SetContact(0.0);
  }
  void SetState(const Eigen::VectorXd& q, const Eigen::Vector3d& base_velocity) {
    Eigen::VectorXd state = Eigen::VectorXd::Zero(kNq + kNv);
    state.head(kNq) = q;
    const Eigen::Matrix3d rotation = math::QuaternionToRotation(q.segment<4>(3));
    state.segment<3>(kNq) = rotation.transpose() * base_velocity;  // base frame
    block_->GetInputPort("state").FixValue(&context(), state);
  }
  void SetContact(double value) {
    block_->GetInputPort("contact").FixValue(&context(), Eigen::VectorXd::Constant(4, value));
  }
  Context& context() { return simulator_->get_mutable_context(); }
  Eigen::VectorXd JointCorrection() {
    return block_->GetOutputPort("q_des").EvalVector(context()) - q_des_;
  }
  Eigen::VectorXd FootCorrection() {
    return block_->GetOutputPort("foot_pos_des").EvalVector(context()) - foot_pos_des_;
  }

  const multibody::Model model_ = A1Model();
  Eigen::Vector3d plan_velocity_{1.0, 0.5, -1.0};
  opt::JointPlan plan_;
  Eigen::VectorXd q_des_, foot_pos_des_;
  std::unique_ptr<PredictedLandingPosture> block_;
  std::unique_ptr<Simulator> simulator_;
};

TEST_F(PredictedLandingPostureTest, AFlightAsPlannedKeepsThePlansPosture) {
  Build({});
  SetState(LandingConfiguration(), plan_velocity_);
  simulator_->AdvanceTo(0.1);  // past the ramp
  EXPECT_LT(JointCorrection().norm(), 1e-9);
  EXPECT_LT(FootCorrection().norm(), 1e-9);
}

TEST_F(PredictedLandingPostureTest, ShiftsEveryFootByTheGainTimesTheVelocityError) {
  PredictedLandingPostureParameters parameters;
  parameters.velocity_gain = 0.1;
  Build(parameters);
  // Touchdown now (the COM at the plan's height), 0.3 m/s faster in x, 0.2 m/s slower in y.
  SetState(LandingConfiguration(), plan_velocity_ + Eigen::Vector3d(0.3, -0.2, 0.0));
  simulator_->AdvanceTo(0.1);  // past the ramp
  const Eigen::Vector3d shift(0.03, -0.02, 0.0);
  const Eigen::VectorXd foot = FootCorrection();
  LegKinematics legs(model_, kA1FootFrames);
  Eigen::VectorXd q = LandingConfiguration();
  legs.Update(q);
  Eigen::VectorXd planned(12);
  for (int i = 0; i < 4; ++i) planned.segment<3>(3 * i) = legs.foot_position(i);
  q.tail(kNj) += JointCorrection();
  legs.Update(q);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((foot.segment<3>(3 * i) - shift).norm(), 1e-9) << foot.segment<3>(3 * i);
    // The joint correction puts the foot there (Newton's steps converged).
    EXPECT_LT((legs.foot_position(i) - planned.segment<3>(3 * i) - shift).norm(), 1e-8);
  }
}

TEST_F(PredictedLandingPostureTest, ClampsTheShiftToMaxFootShift) {
  PredictedLandingPostureParameters parameters;
  parameters.velocity_gain = 0.1;
  parameters.max_foot_shift = 0.1;
  Build(parameters);
  SetState(LandingConfiguration(), plan_velocity_ + Eigen::Vector3d(3.0, 4.0, 0.0));
  simulator_->AdvanceTo(0.1);  // past the ramp
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((FootCorrection().segment<3>(3 * i) - Eigen::Vector3d(0.06, 0.08, 0.0)).norm(), 1e-9);
  }
}

TEST_F(PredictedLandingPostureTest, PutsTheFeetOfATiltedBodyWhereThePlanHasThemFromTheCom) {
  Build({});
  // The plan's feet relative to its COM (world).
  const Eigen::VectorXd q_plan = LandingConfiguration();
  multibody::Data data(model_);
  LegKinematics legs(model_, kA1FootFrames);
  const Eigen::Vector3d plan_com = multibody::CenterOfMass(model_, data, q_plan);
  legs.Update(q_plan);
  Eigen::Vector3d offsets[4];
  for (int i = 0; i < 4; ++i) {
    offsets[i] = q_plan.head<3>() + legs.hip_position(i) + legs.foot_position(i) - plan_com;
  }
  // The same touchdown with the trunk rolled 12° and pitched −5° (heading unchanged).
  Eigen::VectorXd q = q_plan;
  const Eigen::Matrix3d rotation = math::Exp(Eigen::Vector3d(0.0, -5.0, 0.0) * M_PI / 180) *
                                   math::Exp(Eigen::Vector3d(12.0, 0.0, 0.0) * M_PI / 180);
  q.segment<4>(3) = math::RotationToQuaternion(rotation);
  const Eigen::Vector3d com = multibody::CenterOfMass(model_, data, q);
  q.head<3>() += plan_com - com;  // the COM where the plan has it: touchdown now
  SetState(q, plan_velocity_);
  simulator_->AdvanceTo(0.1);  // past the ramp
  q.tail(kNj) += JointCorrection();
  legs.Update(q);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d foot =
        q.head<3>() + rotation * (legs.hip_position(i) + legs.foot_position(i));
    EXPECT_LT((foot - plan_com - offsets[i]).norm(), 1e-8) << "foot " << i;
  }
  EXPECT_GT(JointCorrection().cwiseAbs().maxCoeff(), 0.1);  // it had to move the legs
}

TEST_F(PredictedLandingPostureTest, HoldsThePlanBeforePosingAndFreezesAtTouchdown) {
  PredictedLandingPostureParameters parameters;
  parameters.ramp_time = 0.02;
  Build(parameters, /*posing_time=*/0.01);
  SetState(LandingConfiguration(), plan_velocity_ + Eigen::Vector3d(0.5, 0.0, 0.0));
  simulator_->AdvanceTo(0.0095);
  EXPECT_TRUE(JointCorrection().isZero());
  EXPECT_TRUE(FootCorrection().isZero());
  // T_posing at 10 ms, ramp 20 ms: the tick at 20 ms blends half of the correction in.
  simulator_->AdvanceTo(0.0205);
  const Eigen::VectorXd half = FootCorrection();
  EXPECT_NEAR(half[0], 0.5 * 0.1 * 0.5, 1e-9);
  SetContact(1.0);
  simulator_->AdvanceTo(0.0305);
  SetContact(0.0);  // a foot bouncing off does not unfreeze it
  simulator_->AdvanceTo(0.06);
  EXPECT_TRUE(FootCorrection().isApprox(half, 1e-12));
}

TEST(PredictedLandingPosture, RejectsParametersOutOfRangeNamingThem) {
  const multibody::Model model = A1Model();
  PredictedLandingPostureParameters parameters;
  parameters.velocity_gain = -0.1;
  EXPECT_THAT([&] { PredictedLandingPosture(model, kA1FootFrames, parameters); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "PredictedLandingPosture: velocity_gain must be >= 0"));
  parameters = {};
  parameters.ik_iterations = 0;
  EXPECT_THAT([&] { PredictedLandingPosture(model, kA1FootFrames, parameters); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "PredictedLandingPosture: ik_iterations must be >= 1"));
}

}  // namespace
}  // namespace caper
