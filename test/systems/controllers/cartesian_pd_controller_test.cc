// LegKinematics and CartesianPdController against hand-computed values and finite differences.

#include "systems/controllers/cartesian_pd_controller.h"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "framework/simulator/simulator.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "systems/controllers/leg_kinematics.h"
#include "test/support/a1_model.h"

namespace caper {
namespace {

using test::kA1FootFrames;

using test::A1Model;

// A1 configuration: base somewhere, tilted, legs at the given (hip, thigh, calf) for every leg.
Eigen::VectorXd A1Configuration(double hip, double thigh, double calf) {
  Eigen::VectorXd q(19);
  q.head<3>() << 0.3, -0.2, 0.5;
  q.segment<4>(3) =
      math::RotationToQuaternion(math::Exp(Eigen::Vector3d(0.3, -0.5, 1.0)));  // any attitude
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(7 + 3 * leg) << hip, thigh, calf;
  return q;
}

TEST(LegKinematics, FindsTheA1LegsAndHipsFromTheTree) {
  const LegKinematics legs(A1Model(), kA1FootFrames);
  ASSERT_EQ(legs.num_feet(), 4);
  EXPECT_EQ(legs.num_joints(), 12);
  EXPECT_EQ(legs.layout().joint_position_offset, 7);
  EXPECT_EQ(legs.layout().joint_velocity_offset, 6);
  // The URDF's hip joint origins: (±0.1805, ∓0.047, 0), FR, FL, RR, RL.
  const double sx[] = {1, 1, -1, -1}, sy[] = {-1, 1, -1, 1};
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_THAT(legs.leg_joints(leg), ::testing::ElementsAre(3 * leg, 3 * leg + 1, 3 * leg + 2));
    EXPECT_TRUE(
        legs.hip_position(leg).isApprox(Eigen::Vector3d(0.1805 * sx[leg], 0.047 * sy[leg], 0.0)))
        << legs.hip_position(leg).transpose();
    for (int k = 0; k < 3; ++k) EXPECT_EQ(legs.leg_of_joint(3 * leg + k), leg);
  }
}

TEST(LegKinematics, FootPositionMatchesTheClosedFormInAnyBasePose) {
  LegKinematics legs(A1Model(), kA1FootFrames);
  // Hip at 0: the leg is planar: p = (−l sin θ − l sin(θ+φ), ∓0.0838, −l cos θ − l cos(θ+φ)).
  const double l = 0.2, t = 0.9, c = -1.8;
  legs.Update(A1Configuration(0.0, t, c));
  for (int leg = 0; leg < 4; ++leg) {
    const double y = leg % 2 == 0 ? -0.0838 : 0.0838;
    const Eigen::Vector3d expected(-l * std::sin(t) - l * std::sin(t + c), y,
                                   -l * std::cos(t) - l * std::cos(t + c));
    EXPECT_TRUE(legs.foot_position(leg).isApprox(expected, 1e-12))
        << legs.foot_position(leg).transpose();
    // Closed-form Jacobian: hip column e_x × p, thigh and calf columns in the sagittal plane.
    Eigen::Matrix3d jacobian;
    jacobian.col(0) = Eigen::Vector3d::UnitX().cross(expected);
    jacobian.col(1) << -l * std::cos(t) - l * std::cos(t + c), 0,
        l * std::sin(t) + l * std::sin(t + c);
    jacobian.col(2) << -l * std::cos(t + c), 0, l * std::sin(t + c);
    EXPECT_TRUE(legs.jacobian(leg).isApprox(jacobian, 1e-12)) << legs.jacobian(leg);
    // The calf turns about e_x with the hip and about e_y with the thigh and the knee (hip at 0).
    Eigen::Matrix3d angular;
    angular << 1, 0, 0, 0, 1, 1, 0, 0, 0;
    EXPECT_TRUE(legs.angular_jacobian(leg).isApprox(angular, 1e-12)) << legs.angular_jacobian(leg);
  }
}

TEST(LegKinematics, JacobianMatchesFiniteDifferencesOfTheFootPosition) {
  LegKinematics legs(A1Model(), kA1FootFrames);
  Eigen::VectorXd q = A1Configuration(0.0, 0.0, 0.0);
  const double angles[12] = {0.3, 0.7, -1.5, -0.2, 1.1, -2.0, 0.5, 0.4, -1.2, -0.6, 1.3, -1.0};
  for (int j = 0; j < 12; ++j) q[7 + j] = angles[j];
  legs.Update(q);
  std::vector<Eigen::Matrix3Xd> jacobians;
  for (int leg = 0; leg < 4; ++leg) jacobians.push_back(legs.jacobian(leg));
  const double h = 1e-6;
  for (int leg = 0; leg < 4; ++leg) {
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd plus = q, minus = q;
      plus[7 + 3 * leg + k] += h;
      minus[7 + 3 * leg + k] -= h;
      legs.Update(plus);
      const Eigen::Vector3d p_plus = legs.foot_position(leg);
      legs.Update(minus);
      const Eigen::Vector3d difference = (p_plus - legs.foot_position(leg)) / (2 * h);
      EXPECT_LT((difference - jacobians[leg].col(k)).norm(), 1e-8)
          << "leg " << leg << " joint " << k;
      // Another leg's joint does not move this foot.
      const int other = (leg + 1) % 4;
      legs.Update(plus);
      const Eigen::Vector3d p_other = legs.foot_position(other);
      legs.Update(minus);
      EXPECT_LT((p_other - legs.foot_position(other)).norm(), 1e-14);
    }
  }
}

// A robot that is not an A1: a floating box with one leg of a yaw joint, a prismatic joint
// and a pitch joint (3 joints), and a two-joint arm with a "paw".
const char* kOddRobot = R"(<?xml version="1.0"?>
<robot name="odd">
  <link name="body"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="yaw" type="revolute"><parent link="body"/><child link="a"/><origin xyz="0.1 0.2 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="a"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0 0 -0.1"/><axis xyz="0 0 -1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="b"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="pitch" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="c"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="toe_fixed" type="fixed"><parent link="c"/><child link="toe"/><origin xyz="0.05 0 -0.2"/></joint>
  <link name="toe"/>
  <joint name="shoulder" type="revolute"><parent link="body"/><child link="d"/><origin xyz="-0.1 0 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="d"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="d"/><child link="e"/><origin xyz="0 0 -0.15"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="e"><inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="paw_fixed" type="fixed"><parent link="e"/><child link="paw"/><origin xyz="0 0 -0.15"/></joint>
  <link name="paw"/>
</robot>)";

TEST(LegKinematics, WorksForAnyTreeAndNamesWhatItCannotResolve) {
  const multibody::Model model = multibody::ModelFromUrdfString(kOddRobot);
  LegKinematics legs(model, {"toe", "paw"});
  EXPECT_EQ(legs.num_joints(), 5);
  EXPECT_THAT(legs.leg_joints(0), ::testing::ElementsAre(0, 1, 2));
  EXPECT_THAT(legs.leg_joints(1), ::testing::ElementsAre(3, 4));
  EXPECT_TRUE(legs.hip_position(0).isApprox(Eigen::Vector3d(0.1, 0.2, 0.0)));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  q.tail(5) << 0.0, 0.05, 0.0, 0.0, 0.0;  // slide 5 cm down
  legs.Update(q);
  EXPECT_TRUE(legs.foot_position(0).isApprox(Eigen::Vector3d(0.05, 0.0, -0.45)))
      << legs.foot_position(0).transpose();
  // ∂p/∂yaw = e_z × p, ∂p/∂slide = −e_z, ∂p/∂pitch = e_y × (toe − pitch origin).
  Eigen::Matrix3d jacobian;
  jacobian << 0, 0, -0.2, 0.05, 0, 0, 0, -1, -0.05;
  EXPECT_TRUE(legs.jacobian(0).isApprox(jacobian, 1e-12)) << legs.jacobian(0);
  EXPECT_EQ(legs.jacobian(1).cols(), 2);

  EXPECT_THAT(
      [&] {
        LegKinematics(model, {"toe", "hoof"});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          "LegKinematics: the model has no foot frame 'hoof'"));
  EXPECT_THAT(
      [&] {
        LegKinematics(model, {"toe", "c"});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          "LegKinematics: joint 'yaw' is on the legs of both 'toe' and 'c'"));
  EXPECT_THAT([&] { LegKinematics(model, {"body"}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  "LegKinematics: foot frame 'body' has no joint between it and the base"));
}

TEST(CartesianPdController, ComputesTheFeedForwardTorqueOfAKnownError) {
  const multibody::Model model = A1Model();
  const Eigen::Vector3d kp(500, 400, 300), kd(10, 8, 6);
  CartesianPdController pd(model, kA1FootFrames, kp, kd);
  Simulator simulator(pd);
  Context& context = simulator.get_mutable_context();

  const double l = 0.2, t = 0.9, c = -1.8;
  Eigen::VectorXd state = Eigen::VectorXd::Zero(19 + 18);
  state.head(19) = A1Configuration(0.0, t, c);
  state.segment<6>(19).setConstant(0.7);  // base motion: irrelevant to feet relative to hips
  Eigen::VectorXd qd_j = Eigen::VectorXd::Zero(12);
  for (int leg = 0; leg < 4; ++leg) qd_j.segment<3>(3 * leg) << 0.5 * leg, 1.0, -2.0;
  state.tail(12) = qd_j;

  // Closed-form foot positions and Jacobians (see the LegKinematics test).
  Eigen::VectorXd p_des(12), v_des(12), tau_des(12);
  std::vector<Eigen::Vector3d> p(4);
  std::vector<Eigen::Matrix3d> jacobian(4);
  for (int leg = 0; leg < 4; ++leg) {
    p[leg] << -l * std::sin(t) - l * std::sin(t + c), leg % 2 == 0 ? -0.0838 : 0.0838,
        -l * std::cos(t) - l * std::cos(t + c);
    jacobian[leg].col(0) = Eigen::Vector3d::UnitX().cross(p[leg]);
    jacobian[leg].col(1) << -l * std::cos(t) - l * std::cos(t + c), 0,
        l * std::sin(t) + l * std::sin(t + c);
    jacobian[leg].col(2) << -l * std::cos(t + c), 0, l * std::sin(t + c);
    p_des.segment<3>(3 * leg) = p[leg] + Eigen::Vector3d(0.01, -0.02 * leg, 0.03);
    v_des.segment<3>(3 * leg) << 0.1, 0.0, -0.1 * leg;
    tau_des.segment<3>(3 * leg) << 1.0, -2.0, 0.5 * leg;
  }
  pd.GetInputPort("state").FixValue(&context, state);
  pd.GetInputPort("foot_pos_des").FixValue(&context, p_des);
  pd.GetInputPort("foot_vel_des").FixValue(&context, v_des);
  pd.GetInputPort("tau_des").FixValue(&context, tau_des);
  EXPECT_TRUE(pd.GetOutputPort("tau_ff").EvalVector(context).isZero());
  simulator.AdvanceTo(5e-4);
  const Eigen::VectorXd& tau = pd.GetOutputPort("tau_ff").EvalVector(context);
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d v_f = jacobian[leg] * qd_j.segment<3>(3 * leg);
    const Eigen::Vector3d force = kp.cwiseProduct(p_des.segment<3>(3 * leg) - p[leg]) +
                                  kd.cwiseProduct(v_des.segment<3>(3 * leg) - v_f);
    const Eigen::Vector3d expected =
        jacobian[leg].transpose() * force + tau_des.segment<3>(3 * leg);
    EXPECT_TRUE(tau.segment<3>(3 * leg).isApprox(expected, 1e-10))
        << "leg " << leg << ": " << tau.segment<3>(3 * leg).transpose() << " vs "
        << expected.transpose();
  }
  // One hand-checked number: FR (leg 0) thigh, error (0.01, 0, 0.03), v_f = J (0, 1, −2).
  {
    const Eigen::Vector3d v_f = jacobian[0].col(1) - 2.0 * jacobian[0].col(2);
    const double fx = 500 * 0.01 + 10 * (0.1 - v_f.x());
    const double fz = 300 * 0.03 + 6 * (0.0 - v_f.z());
    EXPECT_NEAR(tau[1], jacobian[0](0, 1) * fx + jacobian[0](2, 1) * fz - 2.0, 1e-10);
  }
}

TEST(CartesianPdController, RejectsNegativeGains) {
  EXPECT_THAT(
      [] {
        CartesianPdController(A1Model(), kA1FootFrames, Eigen::Vector3d(1, -1, 1),
                              Eigen::Vector3d::Ones());
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          "CartesianPdController: gains must be finite and non-negative"));
}

}  // namespace
}  // namespace caper
