#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

#include "models/a1/a1_parameters.h"

#include "models/a1/a1_srb_model.h"

namespace caper::a1 {
namespace {

TEST(A1SrbModelTest, OptionsAreConsistent) {
  const srb::SrbModel<double> crouch = MakeA1SrbModel();
  const srb::SrbModel<double> trunk = MakeA1SrbModel(A1SrbInertia::kTrunkOnly);
  EXPECT_DOUBLE_EQ(crouch.mass(), 4.713 + 4 * 1.935);
  // Table I of the paper, which truncates to three decimals.
  EXPECT_NEAR(trunk.inertia()(0, 0), 0.017, 1e-3);
  EXPECT_NEAR(trunk.inertia()(1, 1), 0.056, 1e-3);
  EXPECT_NEAR(trunk.inertia()(2, 2), 0.065, 1e-3);
  // The composite inertia includes the trunk's and is several times larger.
  for (int i = 0; i < 3; ++i) EXPECT_GT(crouch.inertia()(i, i), 5 * trunk.inertia()(i, i));
}

// Composite inertia about the whole-robot COM, trunk axes, of the project's URDF with every leg
// at `leg_pose`, by walking the joint origins (all rpy = 0) and the joint rotations.
Eigen::Matrix3d CompositeInertia(const std::array<double, 3>& leg_pose) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(A1UrdfPath());
  EXPECT_NE(model, nullptr);
  const std::map<std::string, int> kind{{"hip", 0}, {"thigh", 1}, {"calf", 2}};
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  struct Part {
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;
  };
  std::vector<Part> parts;
  for (const auto& [name, link] : model->links_) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (urdf::LinkConstSharedPtr at = link; at->parent_joint;
         at = model->getLink(at->parent_joint->parent_link_name)) {
      const urdf::Joint& joint = *at->parent_joint;
      const urdf::Vector3& o = joint.parent_to_joint_origin_transform.position;
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translation() << o.x, o.y, o.z;
      if (joint.type == urdf::Joint::REVOLUTE) {
        const int j = kind.at(joint.name.substr(3, joint.name.size() - 9));
        step.rotate(Eigen::AngleAxisd(leg_pose[j],
                                      Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z)));
      }
      pose = step * pose;
    }
    const urdf::Inertial& in = *link->inertial;
    Eigen::Matrix3d local;
    local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d com =
        pose * Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z);
    parts.push_back({in.mass, com, pose.linear() * local * pose.linear().transpose()});
    mass += in.mass;
    moment += in.mass * com;
  }
  const Eigen::Vector3d center = moment / mass;
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  for (const Part& part : parts) {
    const Eigen::Vector3d r = part.com - center;
    total += part.inertia +
             part.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return total;
}

TEST(A1SrbModelTest, CompositeInertiaMatchesThePublishedConstants) {
  // The values this project documented before they were computed from the multibody model
  // (five significant digits); the crouch one is MakeA1SrbModel's default.
  Eigen::Matrix3d crouch, standing;
  crouch << 0.11091, -0.00014085, -0.0065781,  //
      -0.00014085, 0.36140, -8.4075e-05,       //
      -0.0065781, -8.4075e-05, 0.42241;
  standing << 0.14080, -0.00011378, -0.010240,  //
      -0.00011378, 0.38099, -0.00017810,        //
      -0.010240, -0.00017810, 0.41210;
  EXPECT_LT((A1CompositeInertiaCrouch() - crouch).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((A1CompositeInertiaStanding() - standing).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_TRUE(MakeA1SrbModel().inertia().isApprox(A1CompositeInertiaCrouch()));
  EXPECT_EQ(MakeA1SrbModel().mass(), A1Parameters{}.total_mass);
  // The general entry point at the crouch pose. The COM lies within a few cm of the trunk's
  // origin; in trunk axes the crouch's folded legs sit higher than the standing ones, and so does
  // the COM.
  const A1Parameters params;
  EXPECT_TRUE(A1CompositeInertia(params.crouch_leg_pose).isApprox(A1CompositeInertiaCrouch()));
  const Eigen::Vector3d com_crouch = A1CompositeCom(params.crouch_leg_pose);
  const Eigen::Vector3d com_standing = A1CompositeCom(params.standing_leg_pose);
  EXPECT_LT(com_crouch.norm(), 0.05);
  EXPECT_LT(com_standing.z(), com_crouch.z());
}

TEST(A1SrbModelTest, CompositeConstantsMatchTheUrdf) {
  const A1Parameters params;
  const Eigen::Matrix3d crouch = CompositeInertia(params.crouch_leg_pose);
  const Eigen::Matrix3d standing = CompositeInertia(params.standing_leg_pose);
  EXPECT_LT((crouch - A1CompositeInertiaCrouch()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((standing - A1CompositeInertiaStanding()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_TRUE(MakeA1SrbModel(A1SrbInertia::kCompositeStanding)
                  .inertia()
                  .isApprox(A1CompositeInertiaStanding()));
}

}  // namespace
}  // namespace caper::a1
