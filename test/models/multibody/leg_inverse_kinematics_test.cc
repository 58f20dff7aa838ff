// SolveLegInverseKinematics (models/multibody/leg_inverse_kinematics.h), the leg IK that the
// full-body initial guess, the FullBodyPlanner's Remark 4 extension and the SRB + kinematics
// baseline share, on the A1.

#include "models/multibody/leg_inverse_kinematics.h"

#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/urdf_parser.h"

namespace caper::multibody {
namespace {

const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

Model A1() {
  UrdfOptions options;
  options.floating_base = true;
  return ModelFromUrdfFile(a1::A1UrdfPath(), options);
}

Eigen::VectorXd Standing(const Model& model) {
  const a1::A1Parameters a1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q.segment<4>(3) << 0, 0, 0, 1;
  q.tail(12) = a1.AllLegs(a1.standing_leg_pose);
  return q;
}

Eigen::Vector3d FootPosition(const Model& model, const Eigen::VectorXd& q, int frame) {
  Data data(model);
  ForwardKinematics(model, data, q);
  return UpdateFramePlacement(model, data, frame).translation();
}

// With the base at a random pose (the target is in the world): reaches a foot position of a
// random configuration of one leg, and moves no other coordinate.
TEST(LegInverseKinematics, ReachesAReachableFootPositionAndTouchesOnlyItsLeg) {
  const Model model = A1();
  Data data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> hip(-0.3, 0.3), thigh(0.5, 1.3), calf(-2.2, -1.3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int foot = trial % 4;
    const int frame = model.FrameIndex(kFeet[foot]);
    Eigen::VectorXd truth = Standing(model);
    truth.head<3>() << unit(rng), unit(rng), 0.3 + 0.1 * unit(rng);
    truth.segment<4>(3) =
        math::RotationToQuaternion(math::Exp(Eigen::Vector3d(unit(rng), unit(rng), unit(rng))));
    // The A1's joints are ordered FR, FL, RR, RL (hip, thigh, calf) after the free joint.
    truth[7 + 3 * foot] = hip(rng);
    truth[8 + 3 * foot] = thigh(rng);
    truth[9 + 3 * foot] = calf(rng);
    const Eigen::Vector3d target = FootPosition(model, truth, frame);
    Eigen::VectorXd q = truth;
    q.segment<3>(7 + 3 * foot) = Standing(model).segment<3>(7 + 3 * foot);
    const Eigen::VectorXd before = q;
    ASSERT_GT((FootPosition(model, q, frame) - target).norm(), 1e-3) << "trial " << trial;
    const LegIkResult r = SolveLegInverseKinematics(model, data, frame, target, &q);
    EXPECT_TRUE(r.converged) << "trial " << trial << ": error " << r.error;
    EXPECT_LT(r.error, 1e-9);
    EXPECT_GT(r.iterations, 0);
    EXPECT_LT((FootPosition(model, q, frame) - target).norm(), 1e-9);
    EXPECT_LT((data.oMf[frame].translation() - target).norm(), 1e-9);  // data holds the result
    for (int i = 0; i < model.nq; ++i) {
      if (i < 7 + 3 * foot || i >= 10 + 3 * foot) {
        EXPECT_EQ(q[i], before[i]) << "coordinate " << i;
      }
    }
  }
}

TEST(LegInverseKinematics, AnUnreachableTargetStopsAtTheJointLimits) {
  const Model model = A1();
  Data data(model);
  Eigen::VectorXd q = Standing(model);
  const int frame = model.FrameIndex("FR_foot");
  const Eigen::Vector3d hip = FootPosition(model, q, model.FrameIndex("FR_hip"));
  const Eigen::Vector3d far = hip + Eigen::Vector3d(0.0, 0.0, -0.6);  // the leg is ~0.4 m long
  const LegIkResult r = SolveLegInverseKinematics(model, data, frame, far, &q);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.error, 0.1);
  EXPECT_EQ(r.iterations, LegIkOptions{}.max_iterations);
  for (int i = 7; i < model.nq; ++i) {
    EXPECT_GE(q[i], model.lower_position_limit[i]);
    EXPECT_LE(q[i], model.upper_position_limit[i]);
  }
}

TEST(LegInverseKinematics, InvalidArgumentsThrow) {
  const Model model = A1();
  Data data(model);
  Eigen::VectorXd q = Standing(model);
  const Eigen::Vector3d target(0.2, -0.1, 0.0);
  EXPECT_THROW(
      SolveLegInverseKinematics(model, data, static_cast<int>(model.frames.size()), target, &q),
      std::invalid_argument);
  // The thigh frame's leg has 2 joints (hip, thigh), the trunk's none.
  EXPECT_THROW(SolveLegInverseKinematics(model, data, model.FrameIndex("FR_thigh"), target, &q),
               std::invalid_argument);
  EXPECT_THROW(SolveLegInverseKinematics(model, data, model.FrameIndex("trunk"), target, &q),
               std::invalid_argument);
  Eigen::VectorXd wrong = Eigen::VectorXd::Zero(12);
  EXPECT_THROW(SolveLegInverseKinematics(model, data, model.FrameIndex("FR_foot"), target, &wrong),
               std::invalid_argument);
  EXPECT_THROW(SolveLegInverseKinematics(model, data, model.FrameIndex("FR_foot"), target, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace caper::multibody
