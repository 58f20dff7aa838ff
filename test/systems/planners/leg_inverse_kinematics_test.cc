// SolveLegInverseKinematics (systems/planners/leg_inverse_kinematics.h), the leg IK that the
// FullBodyPlanner's Remark 4 extension and the SRB + kinematics baseline share, on the A1.

#include "systems/planners/leg_inverse_kinematics.h"

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"

namespace caper {
namespace {

const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

Eigen::VectorXd Standing(const multibody::Model& model) {
  const a1::A1Parameters a1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q.segment<4>(3) << 0, 0, 0, 1;
  q.tail(12) = a1.AllLegs(a1.standing_leg_pose);
  return q;
}

TEST(LegInverseKinematics, ReachesAReachableFootPositionAndTouchesOnlyItsLeg) {
  const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath());
  LegKinematics legs(model, kFeet);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> hip(-0.3, 0.3), thigh(0.5, 1.3), calf(-2.2, -1.3);
  for (int trial = 0; trial < 20; ++trial) {
    const int foot = trial % 4;
    Eigen::VectorXd truth = Standing(model);
    const std::vector<int>& joints = legs.leg_joints(foot);
    truth[7 + joints[0]] = hip(rng);
    truth[7 + joints[1]] = thigh(rng);
    truth[7 + joints[2]] = calf(rng);
    legs.Update(truth);
    const Eigen::Vector3d target = legs.foot_position(foot);
    Eigen::VectorXd q = Standing(model);
    const Eigen::VectorXd before = q;
    const LegIkResult r = SolveLegInverseKinematics(legs, foot, target, &q);
    EXPECT_TRUE(r.converged) << "trial " << trial << ": error " << r.error;
    EXPECT_LT(r.error, 1e-9);
    EXPECT_GT(r.iterations, 0);
    EXPECT_LT((legs.foot_position(foot) - target).norm(), 1e-9);  // legs holds the result
    for (int i = 0; i < model.nq; ++i) {
      const bool on_leg = i >= 7 && legs.leg_of_joint(i - 7) == foot;
      if (!on_leg) {
        EXPECT_EQ(q[i], before[i]) << "coordinate " << i;
      }
    }
  }
}

TEST(LegInverseKinematics, AnUnreachableTargetStopsAtTheJointLimits) {
  const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath());
  LegKinematics legs(model, kFeet);
  Eigen::VectorXd q = Standing(model);
  const Eigen::Vector3d far(0.0, 0.0, -0.6);  // the leg is about 0.4 m long
  const LegIkResult r = SolveLegInverseKinematics(legs, 0, far, &q);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.error, 0.1);
  for (int i = 7; i < model.nq; ++i) {
    EXPECT_GE(q[i], model.lower_position_limit[i]);
    EXPECT_LE(q[i], model.upper_position_limit[i]);
  }
  EXPECT_THROW(SolveLegInverseKinematics(legs, 4, far, &q), std::invalid_argument);
  Eigen::VectorXd wrong = Eigen::VectorXd::Zero(12);
  EXPECT_THROW(SolveLegInverseKinematics(legs, 0, far, &wrong), std::invalid_argument);
}

}  // namespace
}  // namespace caper
