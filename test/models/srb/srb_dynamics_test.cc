#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "models/srb/srb_dynamics.h"
#include "models/srb/srb_integrator.h"

namespace caper::srb {
namespace {

Eigen::Matrix3d GenericInertia() {
  Eigen::Matrix3d inertia;
  inertia << 0.12, 0.01, -0.02,  //
      0.01, 0.35, 0.015,         //
      -0.02, 0.015, 0.41;
  return inertia;
}

Eigen::Matrix3d SomeRotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()) *
          Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

SrbState Simulate(const SrbModel<double>& model, SrbState state, const Eigen::Matrix3Xd& forces,
                  const Eigen::Matrix3Xd& feet, double duration, int steps) {
  const double dt = duration / steps;
  for (int i = 0; i < steps; ++i) state = IntegrateSrbStep(model, state, forces, feet, dt);
  return state;
}

TEST(SrbModelTest, RejectsBadParameters) {
  EXPECT_THROW(SrbModel<double>(0.0, Eigen::Matrix3d::Identity()), std::invalid_argument);
  EXPECT_THROW(SrbModel<double>(-1.0, Eigen::Matrix3d::Identity()), std::invalid_argument);
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(SrbModel<double>(1.0, asymmetric), std::invalid_argument);
  EXPECT_THROW(SrbModel<double>(1.0, Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()),
               std::invalid_argument);
  const SrbModel<double> model(2.0, GenericInertia());
  EXPECT_TRUE((model.inertia() * model.inertia_inverse()).isIdentity(1e-12));
  EXPECT_EQ(model.gravity(), Eigen::Vector3d(0, 0, -9.81));
}

TEST(SrbDynamicsTest, RejectsMismatchedFeet) {
  const SrbModel<double> model(2.0, GenericInertia());
  const Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, 2);
  const Eigen::Matrix3Xd feet = Eigen::Matrix3Xd::Zero(3, 3);
  EXPECT_THROW(ComputeSrbAcceleration(model, Eigen::Matrix3d::Identity().eval(),
                                      Eigen::Vector3d::Zero().eval(),
                                      Eigen::Vector3d::Zero().eval(), forces, feet),
               std::invalid_argument);
  EXPECT_THROW(IntegrateSrbStep(model, SrbState{}, forces, feet, 0.01), std::invalid_argument);
  EXPECT_THROW(IntegrateSrbStep(model, SrbState{}, forces, forces, 0.0), std::invalid_argument);
}

TEST(SrbDynamicsTest, FreeBodyConservesAngularMomentumAndEnergy) {
  const SrbModel<double> model(3.0, GenericInertia(), Eigen::Vector3d::Zero());
  SrbState state;
  state.rotation = SomeRotation();
  state.angular_velocity << 2.0, -5.0, 3.0;  // not near a principal axis
  const Eigen::Vector3d momentum0 = state.rotation * model.inertia() * state.angular_velocity;
  const double energy0 = 0.5 * state.angular_velocity.dot(model.inertia() * state.angular_velocity);
  const Eigen::Matrix3Xd none(3, 0);
  const SrbState end = Simulate(model, state, none, none, 3.0, 6000);
  const Eigen::Vector3d momentum1 = end.rotation * model.inertia() * end.angular_velocity;
  const double energy1 = 0.5 * end.angular_velocity.dot(model.inertia() * end.angular_velocity);
  EXPECT_LT((momentum1 - momentum0).norm(), 1e-8 * momentum0.norm());
  EXPECT_NEAR(energy1, energy0, 1e-8 * energy0);
  EXPECT_TRUE((end.rotation.transpose() * end.rotation).isIdentity(1e-12));
  EXPECT_NEAR(end.rotation.determinant(), 1.0, 1e-12);
  // The body did turn: the test is not vacuous.
  EXPECT_GT((end.angular_velocity - state.angular_velocity).norm(), 0.5);
}

TEST(SrbDynamicsTest, AxisymmetricBodyPrecessesAtClosedFormRate) {
  const double i1 = 0.2;
  const double i3 = 0.5;
  const SrbModel<double> model(1.0, Eigen::Vector3d(i1, i1, i3).asDiagonal().toDenseMatrix(),
                               Eigen::Vector3d::Zero());
  SrbState state;
  state.rotation = SomeRotation();
  const double a = 1.5;
  const double w3 = 4.0;
  state.angular_velocity << a, 0.0, w3;
  const double t = 2.0;
  const SrbState end =
      Simulate(model, state, Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0), t, 4000);

  // Body frame: (Ω1, Ω2) turns at λ = (I3 - I1) Ω3 / I1, Ω3 stays constant.
  const double lambda = (i3 - i1) * w3 / i1;
  EXPECT_NEAR(end.angular_velocity.x(), a * std::cos(lambda * t), 1e-9);
  EXPECT_NEAR(end.angular_velocity.y(), a * std::sin(lambda * t), 1e-9);
  EXPECT_NEAR(end.angular_velocity.z(), w3, 1e-12);

  // World frame: the symmetry axis precesses about L at |L| / I1.
  const Eigen::Vector3d momentum = state.rotation * model.inertia() * state.angular_velocity;
  const Eigen::Matrix3d precession =
      Eigen::AngleAxisd(momentum.norm() / i1 * t, momentum.normalized()).toRotationMatrix();
  const Eigen::Vector3d axis_expected = precession * state.rotation.col(2);
  EXPECT_LT((end.rotation.col(2) - axis_expected).norm(), 1e-8);
}

TEST(SrbDynamicsTest, VerticalForcesThroughComDoNotRotate) {
  const SrbModel<double> model(12.0, GenericInertia());
  const Eigen::Vector3d p(0.3, -0.2, 0.25);
  Eigen::Matrix3Xd forces(3, 2);
  Eigen::Matrix3Xd feet(3, 2);
  forces << 0, 0, 0, 0, 60, 40;
  // Each foot straight below the COM; no lever arm in x or y.
  feet.col(0) = p - Eigen::Vector3d(0, 0, 0.25);
  feet.col(1) = p - Eigen::Vector3d(0, 0, 0.1);
  const auto acc = ComputeSrbAcceleration(model, SomeRotation(), Eigen::Vector3d::Zero().eval(), p,
                                          forces, feet);
  EXPECT_LT(acc.angular.norm(), 1e-14);
  EXPECT_TRUE(acc.linear.isApprox(Eigen::Vector3d(0, 0, 100.0 / 12.0 - 9.81), 1e-14));
}

TEST(SrbDynamicsTest, LeverArmGivesRightHandTorque) {
  const Eigen::Matrix3d inertia = GenericInertia();
  const SrbModel<double> model(12.0, inertia);
  const Eigen::Vector3d p(0.0, 0.0, 0.3);
  const double lever = 0.2;
  const double push = 50.0;
  Eigen::Matrix3Xd forces(3, 1);
  Eigen::Matrix3Xd feet(3, 1);
  forces.col(0) << 0, 0, push;
  feet.col(0) = p + Eigen::Vector3d(lever, 0, 0);
  // Pushing up in front of the COM pitches the nose up: a torque about -y of lever·push.
  const Eigen::Vector3d world_torque(0, -lever * push, 0);
  const auto level = ComputeSrbAcceleration(model, Eigen::Matrix3d::Identity().eval(),
                                            Eigen::Vector3d::Zero().eval(), p, forces, feet);
  EXPECT_TRUE(level.angular.isApprox(inertia.inverse() * world_torque, 1e-12));
  // With the body yawed by 90°, the same world torque is about body +x.
  const Eigen::Matrix3d yawed = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  const auto turned =
      ComputeSrbAcceleration(model, yawed, Eigen::Vector3d::Zero().eval(), p, forces, feet);
  EXPECT_TRUE(
      turned.angular.isApprox(inertia.inverse() * Eigen::Vector3d(-lever * push, 0, 0), 1e-12));
}

TEST(SrbDynamicsTest, AutoDiffMatchesFiniteDifferences) {
  constexpr int kFeet = 2;
  constexpr int kInputs = 9 + 3 + 3 + 3 * kFeet * 2;
  using Ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const SrbModel<double> model(12.0, GenericInertia());

  Eigen::VectorXd x(kInputs);
  const Eigen::Matrix3d r = SomeRotation();
  x.head<9>() = Eigen::Map<const Eigen::VectorXd>(r.data(), 9);
  x.segment<3>(9) << 0.4, -1.2, 2.0;
  x.segment<3>(12) << 0.1, 0.05, 0.28;
  x.segment<6>(15) << 5, -3, 60, -4, 2, 70;
  x.segment<6>(21) << 0.18, -0.13, 0.0, -0.18, 0.13, 0.02;

  auto evaluate = [&](const auto& input) {
    using T = typename std::decay_t<decltype(input)>::Scalar;
    const Eigen::Matrix<T, 3, 3> rotation = Eigen::Map<const Eigen::Matrix<T, 3, 3>>(input.data());
    const Eigen::Matrix<T, 3, 1> omega = input.template segment<3>(9);
    const Eigen::Matrix<T, 3, 1> p = input.template segment<3>(12);
    const Eigen::Matrix<T, 3, kFeet> forces =
        Eigen::Map<const Eigen::Matrix<T, 3, kFeet>>(input.data() + 15);
    const Eigen::Matrix<T, 3, kFeet> feet =
        Eigen::Map<const Eigen::Matrix<T, 3, kFeet>>(input.data() + 21);
    const SrbAcceleration<T> acc = ComputeSrbAcceleration(model, rotation, omega, p, forces, feet);
    Eigen::Matrix<T, 6, 1> out;
    out << acc.linear, acc.angular;
    return out;
  };

  Eigen::Matrix<Ad, Eigen::Dynamic, 1> x_ad(kInputs);
  for (int i = 0; i < kInputs; ++i) x_ad(i) = Ad(x(i), kInputs, i);
  const Eigen::Matrix<Ad, 6, 1> out_ad = evaluate(x_ad);
  const Eigen::Matrix<double, 6, 1> value = evaluate(x);

  const double h = 1e-6;
  for (int i = 0; i < kInputs; ++i) {
    Eigen::VectorXd plus = x;
    Eigen::VectorXd minus = x;
    plus(i) += h;
    minus(i) -= h;
    const Eigen::Matrix<double, 6, 1> fd = (evaluate(plus) - evaluate(minus)) / (2 * h);
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(out_ad(k).derivatives()(i), fd(k), 1e-5 * (1.0 + std::abs(fd(k))))
          << "output " << k << " input " << i;
    }
  }
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(out_ad(k).value(), value(k));

  // The model itself can carry AutoDiff scalars too.
  const SrbModel<Ad> model_ad = model.cast<Ad>();
  EXPECT_DOUBLE_EQ(model_ad.mass().value(), 12.0);
}

TEST(SrbIntegratorTest, FourthOrderWithFeetAndGravity) {
  const SrbModel<double> model(12.0, GenericInertia());
  SrbState state;
  state.rotation = SomeRotation();
  state.position << 0, 0, 0.3;
  state.velocity << 0.5, 0.1, 1.0;
  state.angular_velocity << 1.0, -2.0, 0.5;
  Eigen::Matrix3Xd forces(3, 2);
  Eigen::Matrix3Xd feet(3, 2);
  forces << 5, -5, 0, 4, 80, 60;
  feet << 0.2, -0.2, -0.1, 0.1, 0.0, 0.0;
  const double t = 0.4;
  const SrbState reference = Simulate(model, state, forces, feet, t, 3200);
  auto error = [&](int steps) {
    const SrbState s = Simulate(model, state, forces, feet, t, steps);
    return (s.rotation - reference.rotation).norm() + (s.position - reference.position).norm() +
           (s.velocity - reference.velocity).norm() +
           (s.angular_velocity - reference.angular_velocity).norm();
  };
  const double coarse = error(20);
  const double fine = error(40);
  EXPECT_GT(coarse / fine, 12.0);  // 16 for fourth order
  EXPECT_LT(coarse / fine, 20.0);
  // Ballistic part of (1a) is exact for RK4 (quadratic in t).
  const Eigen::Vector3d accel = forces.rowwise().sum() / 12.0 + model.gravity();
  EXPECT_TRUE(reference.position.isApprox(state.position + state.velocity * t + 0.5 * accel * t * t,
                                          1e-12));
}

}  // namespace
}  // namespace caper::srb
