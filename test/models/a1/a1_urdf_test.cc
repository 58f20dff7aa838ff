#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Dense>

#include "models/a1/a1_parameters.h"

namespace caper::a1 {
namespace {

class A1UrdfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = urdf::parseURDFFile(A1UrdfPath());
    ASSERT_NE(model_, nullptr) << "could not parse " << A1UrdfPath();
  }

  // Pose of `link` in the trunk frame at zero joint angles, by composing the joint origins.
  Eigen::Isometry3d LinkPoseAtZero(const std::string& link) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    urdf::LinkConstSharedPtr current = model_->getLink(link);
    while (current && current->parent_joint) {
      const urdf::Pose& origin = current->parent_joint->parent_to_joint_origin_transform;
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.linear() = Eigen::Quaterniond(origin.rotation.w, origin.rotation.x, origin.rotation.y,
                                         origin.rotation.z)
                          .toRotationMatrix();
      step.translation() << origin.position.x, origin.position.y, origin.position.z;
      pose = step * pose;
      current = model_->getLink(current->parent_joint->parent_link_name);
    }
    return pose;
  }

  urdf::ModelInterfaceSharedPtr model_;
  A1Parameters params_;
};

TEST_F(A1UrdfTest, RootIsTrunk) { EXPECT_EQ(model_->getRoot()->name, "trunk"); }

TEST_F(A1UrdfTest, TwelveRevoluteJointsWithAxesAndLimits) {
  int revolute = 0;
  for (const auto& [name, joint] : model_->joints_) {
    if (joint->type == urdf::Joint::REVOLUTE) ++revolute;
  }
  EXPECT_EQ(revolute, 12);

  const std::array<std::string, 3> kinds{"hip", "thigh", "calf"};
  const std::array<Eigen::Vector3d, 3> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitY()};
  for (const auto leg : params_.leg_names) {
    for (int j = 0; j < 3; ++j) {
      const std::string name = std::string(leg) + "_" + kinds[j] + "_joint";
      urdf::JointConstSharedPtr joint = model_->getJoint(name);
      ASSERT_NE(joint, nullptr) << name;
      EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE) << name;
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      EXPECT_TRUE(axis.isApprox(axes[j])) << name << " axis " << axis.transpose();
      ASSERT_NE(joint->limits, nullptr) << name;
      EXPECT_DOUBLE_EQ(joint->limits->lower, params_.JointRangeOf(j).lower) << name;
      EXPECT_DOUBLE_EQ(joint->limits->upper, params_.JointRangeOf(j).upper) << name;
      EXPECT_DOUBLE_EQ(joint->limits->effort, 33.5) << name;
      EXPECT_DOUBLE_EQ(joint->limits->velocity, 21.0) << name;
      ASSERT_NE(joint->dynamics, nullptr) << name;
      EXPECT_DOUBLE_EQ(joint->dynamics->damping, params_.joint_damping) << name;
      EXPECT_DOUBLE_EQ(joint->dynamics->friction, params_.joint_friction) << name;
    }
    urdf::JointConstSharedPtr foot = model_->getJoint(std::string(leg) + "_foot_fixed");
    ASSERT_NE(foot, nullptr);
    EXPECT_EQ(foot->type, urdf::Joint::FIXED);
  }
  // The joint ranges are the paper's degrees: ±46°, -60..240°, -154.5..-52.5°.
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(params_.hip_range.upper, 46 * deg, 1e-9);
  EXPECT_NEAR(params_.thigh_range.lower, -60 * deg, 1e-9);
  EXPECT_NEAR(params_.thigh_range.upper, 240 * deg, 1e-9);
  EXPECT_NEAR(params_.calf_range.lower, -154.5 * deg, 1e-9);
  EXPECT_NEAR(params_.calf_range.upper, -52.5 * deg, 1e-9);
}

TEST_F(A1UrdfTest, TotalMassIsTheDocumentedSum) {
  double mass = 0.0;
  for (const auto& [name, link] : model_->links_) {
    if (link->inertial) mass += link->inertial->mass;
  }
  const double expected = 4.713 + 4 * (0.696 + 1.013 + 0.166 + 0.06);
  EXPECT_NEAR(mass, expected, 1e-12);
  EXPECT_NEAR(params_.total_mass, expected, 1e-12);
}

TEST_F(A1UrdfTest, FeetAtZeroAnglesMatchTheKinematics) {
  // Hip at (±0.1805, ±0.047, 0), thigh offset ±0.0838, thigh and calf 0.2 each.
  const std::map<std::string, Eigen::Vector3d> expected{{"FR", {0.1805, -0.1308, -0.4}},
                                                        {"FL", {0.1805, 0.1308, -0.4}},
                                                        {"RR", {-0.1805, -0.1308, -0.4}},
                                                        {"RL", {-0.1805, 0.1308, -0.4}}};
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d foot =
        LinkPoseAtZero(std::string(params_.foot_frames[leg])).translation();
    EXPECT_TRUE(foot.isApprox(expected.at(std::string(params_.leg_names[leg])), 1e-12))
        << params_.leg_names[leg] << ": " << foot.transpose();
  }
}

TEST_F(A1UrdfTest, FootSpheresHaveTheFootRadius) {
  for (const auto frame : params_.foot_frames) {
    urdf::LinkConstSharedPtr foot = model_->getLink(std::string(frame));
    ASSERT_NE(foot, nullptr);
    ASSERT_EQ(foot->collision_array.size(), 1u);
    ASSERT_EQ(foot->collision_array[0]->geometry->type, urdf::Geometry::SPHERE);
    const auto sphere = std::static_pointer_cast<urdf::Sphere>(foot->collision_array[0]->geometry);
    EXPECT_DOUBLE_EQ(sphere->radius, params_.foot_radius);
    EXPECT_DOUBLE_EQ(params_.foot_radius, 0.02);
  }
}

TEST_F(A1UrdfTest, KneeSphereAtCalfOrigin) {
  for (const auto leg : params_.leg_names) {
    urdf::LinkConstSharedPtr calf = model_->getLink(std::string(leg) + "_calf");
    ASSERT_NE(calf, nullptr);
    bool found = false;
    for (const auto& collision : calf->collision_array) {
      if (collision->geometry->type != urdf::Geometry::SPHERE) continue;
      found = true;
      const urdf::Vector3& at = collision->origin.position;
      EXPECT_EQ(at.x * at.x + at.y * at.y + at.z * at.z, 0.0);
    }
    EXPECT_TRUE(found) << leg;
  }
}

TEST_F(A1UrdfTest, EveryMovingLinkHasPositiveDefiniteInertia) {
  int moving = 0;
  for (const auto& [name, link] : model_->links_) {
    ASSERT_NE(link->inertial, nullptr) << name;
    const urdf::Inertial& in = *link->inertial;
    EXPECT_GT(in.mass, 0.0) << name;
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d eig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0) << name;
    // Principal moments of a physical body satisfy the triangle inequality.
    EXPECT_LE(eig(2), eig(0) + eig(1) + 1e-12) << name;
    ++moving;
  }
  EXPECT_EQ(moving, 17);
}

TEST(ActuatorModelTest, TorqueLimitCapAtRestAndZeroAtNoLoadSpeed) {
  const ActuatorModel actuator;
  const double k = actuator.gear_ratio * actuator.torque_constant;
  const double no_load = actuator.max_voltage / k;
  EXPECT_NEAR(actuator.NoLoadSpeed(), no_load, 1e-12);
  EXPECT_NEAR(no_load, 21.5, 1e-12);  // gr·Kt = 8.5·4/34 = 1
  EXPECT_DOUBLE_EQ(actuator.TorqueLimit(0.0), 33.5);
  EXPECT_NEAR(actuator.TorqueLimit(no_load), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(actuator.TorqueLimit(no_load + 5.0), 0.0);
  EXPECT_DOUBLE_EQ(actuator.TorqueLimit(-3.0), actuator.TorqueLimit(3.0));
}

TEST(ActuatorModelTest, TorqueRangeSatisfiesTheVoltageBound) {
  const ActuatorModel a;
  const double k = a.gear_ratio * a.torque_constant;
  for (double speed = -25.0; speed <= 25.0; speed += 0.5) {
    const TorqueRange range = a.TorqueRangeAt(speed);
    for (const double tau : {range.lower, range.upper}) {
      const double voltage = tau * a.winding_resistance / k + speed * k;
      EXPECT_LE(std::abs(voltage), a.max_voltage + 1e-9) << speed;
      EXPECT_LE(std::abs(tau), a.max_joint_torque + 1e-12) << speed;
    }
    // Either the torque cap or the voltage bound is active at each end.
    const double v_upper = range.upper * a.winding_resistance / k + speed * k;
    EXPECT_TRUE(range.upper == a.max_joint_torque || std::abs(v_upper - a.max_voltage) < 1e-9);
  }
  // In the linear region the limit falls with slope (gr·Kt)²/R.
  const double slope = (a.TorqueLimit(15.0) - a.TorqueLimit(16.0));
  EXPECT_NEAR(slope, k * k / a.winding_resistance, 1e-9);
}

TEST(ActuatorModelTest, RejectsBadInput) {
  ActuatorModel a;
  EXPECT_THROW(a.TorqueRangeAt(std::nan("")), std::invalid_argument);
  a.winding_resistance = 0.0;
  EXPECT_THROW(a.TorqueLimit(1.0), std::invalid_argument);
  const A1Parameters p;
  EXPECT_THROW(p.JointRangeOf(3), std::invalid_argument);
}

TEST(A1ParametersTest, PosesAndNamesInLegOrder) {
  const A1Parameters p;
  const auto names = p.JointNames();
  EXPECT_EQ(names[0], "FR_hip_joint");
  EXPECT_EQ(names[5], "FL_calf_joint");
  EXPECT_EQ(names[11], "RL_calf_joint");
  const auto q = p.AllLegs(p.crouch_leg_pose);
  for (int leg = 0; leg < 4; ++leg) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(q(3 * leg + j), p.crouch_leg_pose[j]);
      EXPECT_GE(q(3 * leg + j), p.JointRangeOf(j).lower);
      EXPECT_LE(q(3 * leg + j), p.JointRangeOf(j).upper);
      EXPECT_GE(p.standing_leg_pose[j], p.JointRangeOf(j).lower);
      EXPECT_LE(p.standing_leg_pose[j], p.JointRangeOf(j).upper);
    }
  }
  // Standing: the foot of a leg at (0, 0.9, -1.8) is 0.2·cos(0.9) + 0.2·cos(-0.9) below the hip,
  // which is within a foot radius of the nominal base height.
  const double foot_depth = 0.2 * std::cos(0.9) + 0.2 * std::cos(0.9 - 1.8);
  EXPECT_NEAR(foot_depth + p.foot_radius, p.standing_height, 0.02);
}

}  // namespace
}  // namespace caper::a1
