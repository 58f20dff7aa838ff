// CheckPlanPhysics on plans whose physics is known in closed form: a rigid ballistic flight obeys
// every bound; a flight falling at the wrong rate, drifting sideways or spinning up is caught by
// exactly its figure; a stance whose forces do not carry the weight, or turn the body where it
// does not turn, is caught by the balance.

#include "optimization/full_body/plan_physics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/kinematics.h"
#include "test/support/a1_model.h"

namespace caper::opt {
namespace {

constexpr int kPlanKnots = 21;
constexpr double kKnotStep = 0.01;
const Eigen::Vector3d kGravityVector(0.0, 0.0, -9.81);

// A plan of the A1 in its standing posture whose base follows p(t) = p0 + v0 t + ½ a t² with
// heading θ(t) = ω0 t + ½ α t² (velocities consistent with it, in the base frame), no contact
// force unless `stance_force` (the total, shared by the four feet).
JointPlan RigidPlan(const Eigen::Vector3d& acceleration, double omega0 = 0.0, double alpha = 0.0,
                    const Eigen::Vector3d& stance_force = Eigen::Vector3d::Zero()) {
  JointPlan plan;
  plan.dt = kKnotStep;
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.q = Eigen::MatrixXd::Zero(19, kPlanKnots);
  plan.v = Eigen::MatrixXd::Zero(18, kPlanKnots);
  plan.joint_torques = Eigen::MatrixXd::Zero(12, kPlanKnots);
  plan.foot_positions = Eigen::MatrixXd::Zero(12, kPlanKnots);
  plan.foot_velocities = Eigen::MatrixXd::Zero(12, kPlanKnots);
  plan.contact_forces = Eigen::MatrixXd::Zero(12, kPlanKnots);
  const Eigen::Vector3d p0(0.0, 0.0, 0.5), v0(0.8, -0.3, 1.5);
  for (int k = 0; k < kPlanKnots; ++k) {
    const double t = k * kKnotStep;
    const double heading = omega0 * t + 0.5 * alpha * t * t;
    const Eigen::Matrix3d rotation = math::Exp(Eigen::Vector3d(0.0, 0.0, heading));
    plan.q.col(k).head<3>() = p0 + v0 * t + 0.5 * acceleration * t * t;
    plan.q.col(k).segment<4>(3) = math::RotationToQuaternion(rotation);
    for (int leg = 0; leg < 4; ++leg) plan.q.col(k).segment<3>(7 + 3 * leg) << 0.0, 0.8, -1.6;
    plan.v.col(k).head<3>() = rotation.transpose() * (v0 + acceleration * t);
    plan.v(5, k) = omega0 + alpha * t;
    for (int foot = 0; foot < 4; ++foot) {
      plan.contact_forces.col(k).segment<3>(3 * foot) = stance_force / 4.0;
    }
  }
  return plan;
}

class PlanPhysicsTest : public ::testing::Test {
 protected:
  const multibody::Model model_ = test::A1Model();
  const PlanContactPoints contacts_{test::kA1FootFrames, 0.02};
};

TEST_F(PlanPhysicsTest, ARigidBallisticFlightObeysEveryBound) {
  const PlanPhysics physics = CheckPlanPhysics(model_, RigidPlan(kGravityVector), contacts_);
  ASSERT_EQ(physics.flights.size(), 1u);
  EXPECT_EQ(physics.flights[0].first_knot, 0);
  EXPECT_EQ(physics.flights[0].last_knot, kPlanKnots - 1);
  EXPECT_TRUE(physics.flights[0].com_acceleration.isApprox(kGravityVector, 1e-9))
      << physics.flights[0].com_acceleration.transpose();
  EXPECT_LT(physics.flights[0].com_fit_residual_m, 1e-12);
  EXPECT_LT(physics.max_vertical_error, 1e-9);
  EXPECT_LT(physics.max_horizontal_acceleration, 1e-9);
  EXPECT_LT(physics.max_angular_momentum_drift, 1e-12);
  EXPECT_TRUE(physics.ok);
}

TEST_F(PlanPhysicsTest, AFlightFallingTooFastOrDriftingSidewaysIsCaught) {
  const PlanPhysics fast =
      CheckPlanPhysics(model_, RigidPlan(Eigen::Vector3d(0.0, 0.0, -10.4)), contacts_);
  EXPECT_NEAR(fast.max_vertical_error, 10.4 / 9.81 - 1.0, 1e-9);
  EXPECT_LT(fast.max_horizontal_acceleration, 1e-9);
  EXPECT_FALSE(fast.ok);
  const PlanPhysics sideways =
      CheckPlanPhysics(model_, RigidPlan(Eigen::Vector3d(0.3, -0.4, -9.81)), contacts_);
  EXPECT_NEAR(sideways.max_horizontal_acceleration, 0.5, 1e-9);
  EXPECT_LT(sideways.max_vertical_error, 1e-9);
  EXPECT_FALSE(sideways.ok);
}

TEST_F(PlanPhysicsTest, AFlightThatSpinsUpIsCaughtByTheAngularMomentumDrift) {
  // Yaw rate 3 → 3.6 rad/s over the flight: L_z grows by 20 %, so the largest deviation from
  // its mean is 0.3 / 3.3 of it. (Yaw is only close to a principal axis of the standing A1:
  // its products of inertia turn L's horizontal part with the trunk, a drift of 0.008 at a
  // steady 3 rad/s, hence the tolerance.)
  const PlanPhysics physics =
      CheckPlanPhysics(model_, RigidPlan(kGravityVector, 3.0, 3.0), contacts_);
  EXPECT_NEAR(physics.max_angular_momentum_drift, 0.3 / 3.3, 0.01);
  EXPECT_FALSE(physics.ok);
}

TEST_F(PlanPhysicsTest, AStanceMustCarryTheWeightWithItsForces) {
  const double weight = model_.TotalMass() * 9.81;
  const Eigen::Vector3d at_rest = Eigen::Vector3d::Zero();
  const PlanPhysics carried = CheckPlanPhysics(
      model_, RigidPlan(at_rest, 0.0, 0.0, Eigen::Vector3d(0, 0, weight)), contacts_);
  EXPECT_TRUE(carried.flights.empty());
  EXPECT_LT(carried.max_stance_force_error, 1e-9);
  const PlanPhysics short_of_it = CheckPlanPhysics(
      model_, RigidPlan(at_rest, 0.0, 0.0, Eigen::Vector3d(0, 0, 0.9 * weight)), contacts_);
  EXPECT_NEAR(short_of_it.max_stance_force_error, 0.1, 1e-9);
  EXPECT_FALSE(short_of_it.ok);
}

// A body at rest whose feet push along the lines from their contact points (one radius below
// the foot centres) through the COM: no moment about the COM, so no angular momentum, as the
// plan has it. Checked with the contact points at the foot centres instead, the same forces turn
// the body by (r e_z) × ΣF every interval, and the figure is the accumulated impulse.
TEST_F(PlanPhysicsTest, AStanceMustTurnTheBodyAsItsForcesMomentsSay) {
  JointPlan plan = RigidPlan(Eigen::Vector3d::Zero());
  multibody::Data data(model_);
  const Eigen::VectorXd q = plan.q.col(0);
  const Eigen::Vector3d com = multibody::CenterOfMass(model_, data, q);
  multibody::UpdateFramePlacements(model_, data);
  const double radius = contacts_.depth;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int foot = 0; foot < 4; ++foot) {
    Eigen::Vector3d point = data.oMf[model_.FrameIndex(test::kA1FootFrames[foot])].translation();
    point.z() -= radius;
    const Eigen::Vector3d force = (30.0 + 5.0 * foot) * (com - point).normalized();
    for (int k = 0; k < kPlanKnots; ++k) plan.contact_forces.col(k).segment<3>(3 * foot) = force;
    total += force;
  }
  EXPECT_LT(CheckPlanPhysics(model_, plan, contacts_).max_stance_angular_error, 1e-12);
  const PlanContactPoints centres{contacts_.foot_frames, 0.0};
  const PlanPhysics at_centres = CheckPlanPhysics(model_, plan, centres);
  const double impulse =
      (kPlanKnots - 1) * kKnotStep * (radius * Eigen::Vector3d::UnitZ()).cross(total).norm();
  EXPECT_NEAR(at_centres.max_stance_angular_error, impulse / kAngularMomentumFloor, 1e-9);
  EXPECT_FALSE(at_centres.ok);
  EXPECT_THROW(CheckPlanPhysics(model_, plan, PlanContactPoints{{"FR_foot"}, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(CheckPlanPhysics(model_, plan, PlanContactPoints{{"a", "b", "c", "d"}, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
