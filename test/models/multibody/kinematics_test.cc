// Frame Jacobians, J̇ v, centre of mass, centroidal momentum and the configuration manifold,
// checked against central finite differences and independent sums.

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "models/multibody/center_of_mass.h"
#include "models/multibody/centroidal.h"
#include "models/multibody/configuration.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The angular velocity w (world) with R(t+h) ≈ Exp(w 2h) R(t-h).
Eigen::Vector3d AngularRate(const Eigen::Matrix3d& before, const Eigen::Matrix3d& after,
                            double dt) {
  const Eigen::AngleAxisd delta(after * before.transpose());
  return delta.axis() * delta.angle() / dt;
}

TEST(Configuration, IntegrateAndDifferenceAreInverse) {
  std::mt19937 rng(11);
  for (const Model& model : testing::TestModels()) {
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q0 = RandomConfiguration(model, rng);
      const VectorXd v = VectorXd::Random(model.nv);
      const VectorXd q1 = Integrate(model, q0, v, 0.7);
      EXPECT_LT((Difference(model, q0, q1) - 0.7 * v).norm(), 1e-10);
      const VectorXd q2 = RandomConfiguration(model, rng);
      const VectorXd d = Difference(model, q0, q2);
      const VectorXd back = Integrate(model, q0, d);
      // Compare as configurations (the quaternion sign is free).
      EXPECT_LT(Difference(model, q2, back).norm(), 1e-9);
    }
  }
  const Model model = ModelFromUrdfFile(testing::A1Path());
  EXPECT_THROW(Integrate(model, VectorXd::Zero(3), VectorXd::Zero(model.nv)),
               std::invalid_argument);
}

TEST(Configuration, FreeJointIntegratesABodyFrameScrew) {
  // A constant body twist for time t: the base moves along the screw M(t) = M0 Exp(V t); check that
  // the finite-difference body twist of the integrated curve is V.
  const Model model = ModelFromUrdfFile(testing::A1Path());
  std::mt19937 rng(12);
  const VectorXd q0 = RandomConfiguration(model, rng);
  const VectorXd v = VectorXd::Random(model.nv);
  const double h = 1e-6;
  const VectorXd d =
      Difference(model, Integrate(model, q0, v, 0.3 - h), Integrate(model, q0, v, 0.3 + h)) /
      (2 * h);
  EXPECT_LT((d - v).norm(), 1e-7);
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(13);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const double h = 1e-6;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      ForwardKinematics(model, data, Integrate(model, q, v, -h));
      const SE3 before = UpdateFramePlacement(model, data, f);
      ForwardKinematics(model, data, Integrate(model, q, v, h));
      const SE3 after = UpdateFramePlacement(model, data, f);
      Vector6<double> expected;
      expected.head<3>() = (after.translation() - before.translation()) / (2 * h);
      expected.tail<3>() = AngularRate(before.rotation(), after.rotation(), 2 * h);

      ForwardKinematics(model, data, q, v);
      const SE3 placement = UpdateFramePlacement(model, data, f);
      Matrix6X<double> jacobian;
      FrameJacobian(model, data, f, ReferenceFrame::kLocalWorldAligned, jacobian);
      EXPECT_LT((jacobian * v - expected).norm(), 1e-7 * (1 + expected.norm()));
      EXPECT_LT(
          (FrameVelocity(model, data, f, ReferenceFrame::kLocalWorldAligned) - jacobian * v).norm(),
          1e-12 * (1 + expected.norm()));
      Matrix6X<double> local;
      FrameJacobian(model, data, f, ReferenceFrame::kLocal, local);
      const Eigen::Matrix3d rt = placement.rotation().transpose();
      EXPECT_LT((local.topRows<3>() - rt * jacobian.topRows<3>()).norm(), 1e-12);
      EXPECT_LT((local.bottomRows<3>() - rt * jacobian.bottomRows<3>()).norm(), 1e-12);
      Matrix6X<double> world;
      FrameJacobian(model, data, f, ReferenceFrame::kWorld, world);
      // Spatial velocity at the world origin: v_o = v_p - w x p.
      const Vector6<double> vw = world * v;
      const Eigen::Vector3d vp = vw.head<3>() + vw.tail<3>().cross(placement.translation());
      EXPECT_LT((vp - expected.head<3>()).norm(), 1e-7 * (1 + expected.norm()));
    }
  }
}

TEST(Kinematics, JacobianTimeDerivativeTimesVMatchesFiniteDifferences) {
  std::mt19937 rng(14);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const double h = 1e-6;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      Matrix6X<double> jm, jp;
      ForwardKinematics(model, data, Integrate(model, q, v, -h));
      FrameJacobian(model, data, f, ReferenceFrame::kLocalWorldAligned, jm);
      ForwardKinematics(model, data, Integrate(model, q, v, h));
      FrameJacobian(model, data, f, ReferenceFrame::kLocalWorldAligned, jp);
      const Vector6<double> expected = (jp - jm) * v / (2 * h);
      const Vector6<double> jdot_v = FrameJacobianTimeDerivativeTimesV(
          model, data, q, v, f, ReferenceFrame::kLocalWorldAligned);
      EXPECT_LT((jdot_v - expected).norm(), 1e-6 * (1 + expected.norm()));
    }
  }
}

TEST(Kinematics, ClassicalAccelerationIsTheDerivativeOfFrameVelocity) {
  // Along q(t), v(t) = v + a t (tangent), d/dt of the world-aligned frame velocity = classical
  // acceleration.
  std::mt19937 rng(15);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd a = VectorXd::Random(model.nv);
    const double h = 1e-6;
    // Second-order accurate q(±h) = q ⊕ (±h v + h²/2 a) is enough for velocity differences.
    const VectorXd qm = Integrate(model, q, -h * v + 0.5 * h * h * a);
    const VectorXd qp = Integrate(model, q, h * v + 0.5 * h * h * a);
    const int f = static_cast<int>(model.frames.size()) - 1;
    ForwardKinematics(model, data, qm, VectorXd(v - h * a));
    const Vector6<double> before =
        FrameVelocity(model, data, f, ReferenceFrame::kLocalWorldAligned);
    ForwardKinematics(model, data, qp, VectorXd(v + h * a));
    const Vector6<double> after = FrameVelocity(model, data, f, ReferenceFrame::kLocalWorldAligned);
    ForwardKinematics(model, data, q, v, a);
    const Vector6<double> expected = (after - before) / (2 * h);
    EXPECT_LT(
        (FrameClassicalAcceleration(model, data, f, ReferenceFrame::kLocalWorldAligned) - expected)
            .norm(),
        1e-5 * (1 + expected.norm()));
  }
}

TEST(CenterOfMass, PositionAndJacobian) {
  std::mt19937 rng(16);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    // Independent sum over bodies.
    ForwardKinematics(model, data, q);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 1; i < model.njoints; ++i) {
      sum += model.inertia[i].mass() * data.oMi[i].ActPoint(model.inertia[i].com());
    }
    EXPECT_LT((CenterOfMass(model, data, q) - sum / model.TotalMass()).norm(), 1e-13);
    const double h = 1e-6;
    const Eigen::Vector3d before = CenterOfMass(model, data, Integrate(model, q, v, -h));
    const Eigen::Vector3d after = CenterOfMass(model, data, Integrate(model, q, v, h));
    const Eigen::Matrix3Xd jcom = CenterOfMassJacobian(model, data, q);
    EXPECT_LT((jcom * v - (after - before) / (2 * h)).norm(), 1e-7);
  }
}

TEST(Centroidal, MomentumMatrixAndMomentum) {
  std::mt19937 rng(17);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    // Independent: sum over bodies of m v_c and I_c w + (c_i - c) x m v_c, world axes.
    const Eigen::Vector3d com = CenterOfMass(model, data, q);
    ForwardKinematics(model, data, q, v);
    Vector6<double> expected = Vector6<double>::Zero();
    for (int i = 1; i < model.njoints; ++i) {
      const SpatialInertia& inertia = model.inertia[i];
      const Eigen::Matrix3d& r = data.oMi[i].rotation();
      const Eigen::Vector3d w = r * data.v[i].tail<3>();
      const Eigen::Vector3d vc =
          r * (data.v[i].head<3>() + data.v[i].tail<3>().cross(inertia.com()));
      const Eigen::Vector3d c = data.oMi[i].ActPoint(inertia.com());
      expected.head<3>() += inertia.mass() * vc;
      expected.tail<3>() +=
          r * inertia.InertiaAboutCom() * r.transpose() * w + (c - com).cross(inertia.mass() * vc);
    }
    const Vector6<double> hg = CentroidalMomentum(model, data, q, v);
    EXPECT_LT((hg - expected).norm(), 1e-12 * (1 + expected.norm()));
    const Matrix6X<double> ag = CentroidalMomentumMatrix(model, data, q);
    EXPECT_LT((ag * v - expected).norm(), 1e-12 * (1 + expected.norm()));
  }
}

}  // namespace
}  // namespace caper::multibody
