#include "models/multibody/urdf_parser.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test/models/multibody/random_urdf.h"

namespace caper::multibody {
namespace {

const char* kTwoLinks = R"(<robot name="r">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="foot"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="z_joint" type="revolute"><parent link="base"/><child link="b"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="33" velocity="21"/><dynamics damping="0.3" friction="0.4"/></joint>
  <joint name="a_joint" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 2"/></joint>
  <joint name="foot_fixed" type="fixed"><parent link="b"/><child link="foot"/><origin xyz="0 0 -0.2"/></joint>
</robot>)";

// A fixed-base robot with one moving link l carrying `inertial`.
std::string WithInertial(const std::string& inertial) {
  return std::string(R"(<robot name="r"><link name="base"/>
  <link name="l">)") +
         inertial + R"(</link>
  <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
}

std::string ErrorOf(const std::string& xml, bool floating = true) {
  UrdfOptions options;
  options.floating_base = floating;
  options.source_name = "test.urdf";
  try {
    ModelFromUrdfString(xml, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(UrdfParser, OrdersJointsDepthFirstInXmlOrder) {
  const Model model = ModelFromUrdfString(kTwoLinks);
  ASSERT_EQ(model.njoints, 4);
  EXPECT_EQ(model.nq, 9);
  EXPECT_EQ(model.nv, 8);
  EXPECT_EQ(model.joint_name[1], "root_joint");
  EXPECT_EQ(model.joint_name[2], "z_joint");  // appears first in the XML, not alphabetically
  EXPECT_EQ(model.joint_name[3], "a_joint");
  EXPECT_EQ(model.ActuatedJointNames(), (std::vector<std::string>{"z_joint", "a_joint"}));
  EXPECT_EQ(model.idx_q[2], 7);
  EXPECT_EQ(model.idx_v[3], 7);
  EXPECT_NEAR(model.joint_axis[3].norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(model.TotalMass(), 4.0);
}

TEST(UrdfParser, KeepsLimitsDampingFramesAndCollisions) {
  const Model model = ModelFromUrdfString(kTwoLinks);
  EXPECT_DOUBLE_EQ(model.lower_position_limit[7], -1.0);
  EXPECT_DOUBLE_EQ(model.upper_position_limit[7], 1.5);
  EXPECT_TRUE(std::isinf(model.upper_position_limit[8]));  // continuous
  EXPECT_DOUBLE_EQ(model.effort_limit[6], 33.0);
  EXPECT_DOUBLE_EQ(model.velocity_limit[6], 21.0);
  EXPECT_DOUBLE_EQ(model.damping[6], 0.3);
  EXPECT_DOUBLE_EQ(model.friction[6], 0.4);
  ASSERT_TRUE(model.HasFrame("foot"));
  const Frame& foot = model.frames[model.FrameIndex("foot")];
  EXPECT_EQ(foot.body, 2);
  EXPECT_NEAR(foot.placement.translation().z(), -0.2, 1e-15);
  ASSERT_EQ(model.collisions.size(), 2u);
  EXPECT_EQ(model.collisions[0].type, GeometryType::kBox);
  EXPECT_DOUBLE_EQ(model.collisions[0].size.y(), 0.2);
  EXPECT_EQ(model.collisions[1].type, GeometryType::kSphere);
  EXPECT_EQ(model.collisions[1].link, "foot");
  EXPECT_EQ(model.collisions[1].body, 2);
  EXPECT_NEAR(model.collisions[1].placement.translation().z(), -0.2, 1e-15);
  EXPECT_THROW(model.FrameIndex("nope"), std::invalid_argument);
}

TEST(UrdfParser, FixedBaseWeldsTheRoot) {
  UrdfOptions options;
  options.floating_base = false;
  const Model model = ModelFromUrdfString(kTwoLinks, options);
  EXPECT_EQ(model.nq, 2);
  EXPECT_EQ(model.nv, 2);
  EXPECT_EQ(model.frames[model.FrameIndex("base")].body, 0);
  EXPECT_DOUBLE_EQ(model.TotalMass(), 2.0);  // the welded root belongs to the world
}

TEST(UrdfParser, MergesFixedChildInertia) {
  // A 1 kg point-like link fixed 0.5 m along x of a 1 kg link: mass 2, CoM at x = 0.25.
  const std::string xml = R"(<robot name="r"><link name="base"/>
  <link name="l"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="m"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="l"/></joint>
  <joint name="f" type="fixed"><parent link="l"/><child link="m"/><origin xyz="0.5 0 0"/></joint></robot>)";
  UrdfOptions options;
  options.floating_base = false;
  const Model model = ModelFromUrdfString(xml, options);
  ASSERT_EQ(model.njoints, 2);
  EXPECT_DOUBLE_EQ(model.inertia[1].mass(), 2.0);
  EXPECT_NEAR(model.inertia[1].com().x(), 0.25, 1e-15);
  // About the CoM: izz = 0.2 + 2 * 1 * 0.25^2, ixx = 0.2.
  EXPECT_NEAR(model.inertia[1].InertiaAboutCom()(2, 2), 0.2 + 2 * 0.0625, 1e-14);
  EXPECT_NEAR(model.inertia[1].InertiaAboutCom()(0, 0), 0.2, 1e-14);
}

TEST(UrdfParser, ReadsRandomTrees) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Model model = ModelFromUrdfString(testing::RandomTreeUrdf(seed));
    EXPECT_EQ(static_cast<int>(model.frames.size()), 8);
    for (int i = 1; i < model.njoints; ++i) EXPECT_LT(model.parent[i], i);
  }
}

TEST(UrdfParser, MissingFile) {
  try {
    ModelFromUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot open file");
  }
}

TEST(UrdfParser, MalformedXml) {
  EXPECT_EQ(ErrorOf("<robot name=\"r\">\n<link name=\"a\">\n</robot>")
                .rfind("test.urdf: malformed XML at line ", 0),
            0u);
}

// Found by the fuzzer under AddressSanitizer: "</>" was taken as closing and self-closing, and
// its one '/' removed twice (out of bounds).
TEST(UrdfParser, AnEmptyClosingTagIsMalformed) {
  EXPECT_EQ(ErrorOf("<robot name=\"r\"><link name=\"a\"></></robot>"),
            "test.urdf: malformed XML at line 1: empty tag name");
}

TEST(UrdfParser, InvalidUrdf) {
  EXPECT_EQ(ErrorOf("<robot name=\"r\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\">"
                    "<parent link=\"a\"/><child link=\"missing\"/></joint></robot>")
                .rfind("test.urdf: invalid URDF", 0),
            0u);
}

TEST(UrdfParser, NoInertialOnMovingLink) {
  EXPECT_EQ(ErrorOf(WithInertial(""), false), "test.urdf: link 'l': no inertial on a moving link");
}

TEST(UrdfParser, NonPositiveMass) {
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="0"/><inertia ixx="1" ixy="0" ixz="0"
             iyy="1" iyz="0" izz="1"/></inertial>)"),
                    false),
            "test.urdf: link 'l': mass must be positive, got 0");
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="-2"/><inertia ixx="1" ixy="0" ixz="0"
             iyy="1" iyz="0" izz="1"/></inertial>)"),
                    false),
            "test.urdf: link 'l': mass must be positive, got -2");
}

TEST(UrdfParser, InertiaNotPositiveDefinite) {
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0"
             iyy="1" iyz="0" izz="1"/></inertial>)"),
                    false),
            "test.urdf: link 'l': inertia is not positive definite");
}

TEST(UrdfParser, ImpossibleBodiesAndLimits) {
  // Principal moments 1, 1, 3: no rigid body has I3 > I1 + I2.
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0"
             iyy="1" iyz="0" izz="3"/></inertial>)"),
                    false),
            "test.urdf: link 'l': principal moments of inertia 1, 1, 3 break the triangle "
            "inequality (no rigid body has them)");
  // A flat plate (I3 = I1 + I2) and URDF rounding of it are physical.
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="1"/><inertia ixx="0.2" ixy="0" ixz="0"
             iyy="0.3" iyz="0" izz="0.5001"/></inertial>)"),
                    false),
            "no error");
  EXPECT_EQ(ErrorOf(WithInertial(R"(<inertial><mass value="1e308"/><inertia ixx="1" ixy="0"
             ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"),
                    false),
            "test.urdf: link 'l': mass 1e+308 kg is over the limit of 1e+06 kg");
  std::string reversed = WithInertial(R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0"
             ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)");
  reversed.replace(reversed.find(R"(lower="-1" upper="1")"), 20, R"(lower="1" upper="-1")");
  EXPECT_EQ(ErrorOf(reversed, false),
            "test.urdf: joint 'j': lower limit 1 is above the upper limit -1");
}

// A joint closing a loop (a link with two parents) and elements nested without end are refused
// before the model builder or the XML parser recurse on them.
TEST(UrdfParser, LoopsAndDeepNestingAreRefused) {
  std::string loop = kTwoLinks;
  loop.insert(loop.find("</robot>"),
              R"(<joint name="loop" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
)");
  EXPECT_EQ(ErrorOf(loop),
            "test.urdf: link 'b' is the child of two joints ('loop' and "
            "'z_joint'): a URDF must be a tree");
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(ErrorOf(deep), "test.urdf: malformed XML at line 1: elements nested deeper than 100");
}

TEST(UrdfParser, UnknownJointType) {
  EXPECT_EQ(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="ball"><parent link="a"/><child link="b"/></joint></robot>)"),
            "test.urdf: joint 'j': unknown joint type 'ball'");
  EXPECT_EQ(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="planar"><parent link="a"/><child link="b"/></joint></robot>)"),
            "test.urdf: joint 'j': unsupported joint type 'planar'");
}

TEST(UrdfParser, ReadsTheA1) {
  const Model model = ModelFromUrdfFile(std::string(CAPER_SOURCE_DIR) + "/data/robots/a1/a1.urdf");
  EXPECT_EQ(model.nq, 19);
  EXPECT_EQ(model.nv, 18);
  for (const char* foot : {"FR_foot", "FL_foot", "RR_foot", "RL_foot"}) {
    EXPECT_TRUE(model.HasFrame(foot)) << foot;
  }
}

}  // namespace
}  // namespace caper::multibody
