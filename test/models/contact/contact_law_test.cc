#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "models/contact/contact_law.h"

namespace caper::contact {
namespace {

constexpr double kGravity = 9.81;

TEST(ContactLawTest, StaticPenetrationMatchesClosedForm) {
  const ContactParameters p;
  const double weight = 12.453 * kGravity / 4.0;
  const double depth = StaticPenetration(weight, p.stiffness);
  EXPECT_NEAR(HuntCrossleyNormalForce(depth, 0.0, p.stiffness, p.dissipation), weight,
              1e-10 * weight);
  // The defaults are meant for the A1: about 1-2 mm per standing foot.
  EXPECT_GT(depth, 1e-3);
  EXPECT_LT(depth, 2e-3);
  // Near-critical damping for the lower leg mass (calf + foot).
  const double leg_mass = 0.166 + 0.06;
  const double linear_stiffness = 1.5 * p.stiffness * std::sqrt(depth);
  const double damping = p.stiffness * depth * std::sqrt(depth) * p.dissipation;
  const double ratio = damping / (2.0 * std::sqrt(linear_stiffness * leg_mass));
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.3);
  EXPECT_THROW(StaticPenetration(-1.0, p.stiffness), std::invalid_argument);
  EXPECT_THROW(StaticPenetration(1.0, 0.0), std::invalid_argument);
}

TEST(ContactLawTest, DroppedMassSettlesAtTheStaticPenetration) {
  const ContactParameters p;
  const double mass = 12.453 / 4.0;
  // 1D: height z of a point mass over the ground, dropped at 0.5 m/s from first touch.
  double z = 0.0;
  double v = -0.5;
  const double dt = 1e-5;
  double min_force = 0.0;
  auto accel = [&](double zz, double vv) {
    const double f = HuntCrossleyNormalForce(-zz, -vv, p.stiffness, p.dissipation);
    min_force = std::min(min_force, f);
    return f / mass - kGravity;
  };
  for (int i = 0; i < 200000; ++i) {  // 2 s, RK4
    const double a1 = accel(z, v);
    const double a2 = accel(z + 0.5 * dt * v, v + 0.5 * dt * a1);
    const double a3 = accel(z + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2);
    const double a4 = accel(z + dt * (v + 0.5 * dt * a2), v + dt * a3);
    z += dt * (v + dt / 6.0 * (a1 + a2 + a3));
    v += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  EXPECT_NEAR(-z, StaticPenetration(mass * kGravity, p.stiffness), 1e-8);
  EXPECT_NEAR(v, 0.0, 1e-6);
  EXPECT_GE(min_force, 0.0);
}

TEST(ContactLawTest, NormalForceContinuousAtTouchAndNeverAttractive) {
  const ContactParameters p;
  for (const double rate : {-20.0, -1.0, 0.0, 1.0, 20.0}) {
    EXPECT_EQ(HuntCrossleyNormalForce(0.0, rate, p.stiffness, p.dissipation), 0.0);
    EXPECT_EQ(HuntCrossleyNormalForce(-1e-3, rate, p.stiffness, p.dissipation), 0.0);
    EXPECT_LT(HuntCrossleyNormalForce(1e-12, rate, p.stiffness, p.dissipation), 1e-9);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> depth(-0.01, 0.02);
  std::uniform_real_distribution<double> rate(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_GE(HuntCrossleyNormalForce(depth(rng), rate(rng), p.stiffness, p.dissipation), 0.0);
  }
  // Separating faster than 1/d releases the contact entirely.
  EXPECT_EQ(HuntCrossleyNormalForce(0.005, -1.01 / p.dissipation, p.stiffness, p.dissipation), 0.0);
  EXPECT_GT(HuntCrossleyNormalForce(0.005, -0.99 / p.dissipation, p.stiffness, p.dissipation), 0.0);
}

TEST(ContactLawTest, FrictionOpposesSlidingAndSaturates) {
  const double mu = 0.6;
  const double fn = 40.0;
  const double v_eps = 0.01;
  EXPECT_EQ(RegularizedFrictionForce(Eigen::Vector3d::Zero(), fn, mu, v_eps).norm(), 0.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d vt(g(rng), g(rng), 0.0);
    vt *= std::pow(10.0, -4.0 + 5.0 * (i / 200.0));  // 1e-4 .. 10 m/s
    const Eigen::Vector3d f = RegularizedFrictionForce(vt, fn, mu, v_eps);
    EXPECT_NEAR(f.dot(vt), -f.norm() * vt.norm(), 1e-9 * f.norm() * vt.norm());
    EXPECT_LT(f.norm(), mu * fn);
  }
  const Eigen::Vector3d fast(3.0, -4.0, 0.0);  // 5 m/s = 500 v_eps
  EXPECT_NEAR(RegularizedFrictionForce(fast, fn, mu, v_eps).norm(), mu * fn, 1e-5 * mu * fn);
  // Viscous below v_eps.
  const Eigen::Vector3d slow(1e-6, 0.0, 0.0);
  EXPECT_NEAR(RegularizedFrictionForce(slow, fn, mu, v_eps).x(), -mu * fn * 1e-6 / v_eps, 1e-10);
}

TEST(ContactLawTest, ContactForceSplitsIntoNormalAndFriction) {
  ContactParameters p;
  p.Validate();
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();
  const Eigen::Vector3d velocity(0.4, 0.1, -0.2);
  const double depth = 0.002;
  const Eigen::Vector3d f = ComputeContactForce(p, -depth, normal, velocity);
  const double vn = velocity.dot(normal);
  const double fn = HuntCrossleyNormalForce(depth, -vn, p.stiffness, p.dissipation);
  EXPECT_NEAR(f.dot(normal), fn, 1e-9);
  const Eigen::Vector3d vt = velocity - vn * normal;
  const Eigen::Vector3d ft = f - f.dot(normal) * normal;
  EXPECT_TRUE(ft.isApprox(RegularizedFrictionForce(vt, fn, p.friction_coefficient, p.slip_velocity),
                          1e-12));
  EXPECT_EQ(ComputeContactForce(p, 1e-4, normal, velocity).norm(), 0.0);
  EXPECT_EQ(ComputeContactForce(p, 0.0, normal, velocity).norm(), 0.0);
  p.slip_velocity = 0.0;
  EXPECT_THROW(p.Validate(), std::invalid_argument);
}

// Steady slope speed by bisection on the friction law itself: friction along the slope equals the
// gravity component m·g·sin α, with f_n = m·g·cos α.
double SolveCreepByBisection(double mu, double slope, double v_eps) {
  const double mass = 2.0;
  const double fn = mass * kGravity * std::cos(slope);
  const double drive = mass * kGravity * std::sin(slope);
  double lo = 0.0;
  double hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double friction =
        -RegularizedFrictionForce(Eigen::Vector3d(mid, 0, 0), fn, mu, v_eps).x();
    (friction < drive ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ContactLawTest, CreepSpeedMatchesForceBalance) {
  const double mu = 0.6;
  const double v_eps = 0.01;
  for (const double slope : {0.0, 0.05, 0.2, 0.45, 0.5}) {
    EXPECT_NEAR(CreepSpeed(mu, slope, v_eps), SolveCreepByBisection(mu, slope, v_eps), 1e-10)
        << slope;
  }
  EXPECT_EQ(CreepSpeed(mu, 0.0, v_eps), 0.0);
  EXPECT_EQ(CreepSpeed(mu, std::atan(mu) + 1e-6, v_eps), std::numeric_limits<double>::infinity());
  EXPECT_THROW(CreepSpeed(0.0, 0.1, v_eps), std::invalid_argument);
  EXPECT_THROW(CreepSpeed(mu, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(CreepSpeed(mu, -0.1, v_eps), std::invalid_argument);
  EXPECT_THROW(CreepSpeed(mu, 2.0, v_eps), std::invalid_argument);
}

TEST(ContactLawTest, BlockOnSlopeCreepsAtThePredictedSpeed) {
  const ContactParameters p;
  const double slope = 0.3;  // rad, below atan(0.6) = 0.54
  const double mass = 1.0;
  const Eigen::Vector3d normal(-std::sin(slope), 0.0, std::cos(slope));  // plane through 0
  const Eigen::Vector3d downhill(-std::cos(slope), 0.0, -std::sin(slope));
  const Eigen::Vector3d gravity(0, 0, -kGravity);
  Eigen::Vector3d x = -StaticPenetration(mass * kGravity * std::cos(slope), p.stiffness) * normal;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  auto accel = [&](const Eigen::Vector3d& xx, const Eigen::Vector3d& vv) -> Eigen::Vector3d {
    return ComputeContactForce(p, xx.dot(normal), normal, vv) / mass + gravity;
  };
  const double dt = 1e-4;
  for (int i = 0; i < 15000; ++i) {  // 1.5 s, RK4
    const Eigen::Vector3d a1 = accel(x, v);
    const Eigen::Vector3d a2 = accel(x + 0.5 * dt * v, v + 0.5 * dt * a1);
    const Eigen::Vector3d a3 = accel(x + 0.5 * dt * (v + 0.5 * dt * a1), v + 0.5 * dt * a2);
    const Eigen::Vector3d a4 = accel(x + dt * (v + 0.5 * dt * a2), v + dt * a3);
    x += dt * (v + dt / 6.0 * (a1 + a2 + a3));
    v += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  const double expected = CreepSpeed(p.friction_coefficient, slope, p.slip_velocity);
  EXPECT_NEAR(v.dot(downhill), expected, 1e-4 * expected);
  EXPECT_NEAR(v.dot(normal), 0.0, 1e-6);
}

}  // namespace
}  // namespace caper::contact
