#include "optimization/full_body/knot_step.h"

#include <random>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/multibody/configuration.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

constexpr double kDt = 0.01;

Eigen::VectorXd RandomConfiguration(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(19);
  q.head<3>() = Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng));
  q.segment<4>(3) =
      math::RotationToQuaternion(math::Exp(Eigen::Vector3d(3 * u(rng), 3 * u(rng), 3 * u(rng))));
  for (int i = 0; i < 12; ++i) q[7 + i] = u(rng);
  return q;
}

KnotVelocity<double> RandomVelocity(std::mt19937& rng, double spin) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KnotVelocity<double> v;
  for (int i = 0; i < 18; ++i) v[i] = 3.0 * u(rng);
  v.segment<3>(3) = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * spin;
  return v;
}

TEST(KnotStepTest, VelocityInvertsTheConfigurationStep) {
  const multibody::Model model = testing::A1Model();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(rng);
    const Eigen::VectorXd v = RandomVelocity(rng, 25.0);
    for (const bool world_frame : {false, true}) {
      const Eigen::VectorXd q_next = KnotStepConfiguration(q, v, kDt, world_frame);
      EXPECT_NEAR(q_next.segment<4>(3).norm(), 1.0, 1e-12);
      EXPECT_LT((KnotStepVelocity(q, q_next, kDt, world_frame) - v).lpNorm<Eigen::Infinity>(),
                1e-9);
    }
    // The SE(3) step is the model's Integrate; the world-frame step moves the base by its world
    // velocity at k + 1, R_{k+1} ν_{k+1} dt.
    const Eigen::VectorXd se3 = KnotStepConfiguration(q, v, kDt, false);
    EXPECT_LT(multibody::Difference(model, multibody::Integrate(model, q, v, kDt), se3)
                  .lpNorm<Eigen::Infinity>(),
              1e-12);
    const Eigen::VectorXd world = KnotStepConfiguration(q, v, kDt, true);
    const Eigen::Matrix3d r_next = math::QuaternionToRotation(Eigen::Vector4d(world.segment<4>(3)));
    EXPECT_LT(((world.head<3>() - q.head<3>()) - r_next * v.head<3>() * kDt).norm(), 1e-12);
  }
}

TEST(KnotStepTest, AccelerationJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const KnotVelocity<double> v = RandomVelocity(rng, 20.0), v_next = RandomVelocity(rng, 20.0);
    Eigen::Matrix<double, 3, 6> e, e_next;
    KnotAccelerationBaseTerms<double>(v, v_next, kDt, true, e, e_next);
    Eigen::Matrix<double, 18, 18> d_v = -Eigen::Matrix<double, 18, 18>::Identity() / kDt;
    Eigen::Matrix<double, 18, 18> d_next = Eigen::Matrix<double, 18, 18>::Identity() / kDt;
    d_v.topLeftCorner<3, 6>() += e;
    d_next.topLeftCorner<3, 6>() += e_next;
    const double h = 1e-6;
    for (int i = 0; i < 18; ++i) {
      KnotVelocity<double> step = KnotVelocity<double>::Zero();
      step[i] = h;
      const KnotVelocity<double> fd_v = (KnotAcceleration<double>(v + step, v_next, kDt, true) -
                                         KnotAcceleration<double>(v - step, v_next, kDt, true)) /
                                        (2 * h);
      const KnotVelocity<double> fd_next = (KnotAcceleration<double>(v, v_next + step, kDt, true) -
                                            KnotAcceleration<double>(v, v_next - step, kDt, true)) /
                                           (2 * h);
      EXPECT_LT((fd_v - d_v.col(i)).lpNorm<Eigen::Infinity>(), 1e-5 * (1.0 + d_v.col(i).norm()))
          << i;
      EXPECT_LT((fd_next - d_next.col(i)).lpNorm<Eigen::Infinity>(),
                1e-5 * (1.0 + d_next.col(i).norm()))
          << i;
    }
  }
}

// A body in free fall whose origin is its centre of mass, spinning at 20 rad/s about a tilted axis
// (the double flips' rate): knots stepped exactly as the world's semi-implicit Euler, u_{k+1} =
// u_k + g dt. Newton's law in the body frame, m (a_lin + ω × ν) = m Rᵀ g, must hold at every knot
// with the transcription's acceleration, to rounding.
TEST(KnotStepTest, FreeFallOfASpinningBodyIsExact) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const Eigen::Vector3d spin = Eigen::Vector3d(1.0, 0.3, -0.2).normalized() * 20.0;
  Eigen::Vector3d p(0.0, 0.0, 2.0), u(0.3, -0.7, 1.1);
  Eigen::Matrix3d r = math::Exp(Eigen::Vector3d(0.2, -0.1, 0.4));
  Eigen::VectorXd q(19), q_prev(19);
  q.setZero();
  q.head<3>() = p;
  q.segment<4>(3) = math::RotationToQuaternion(r);
  std::vector<Eigen::VectorXd> knots{q};
  for (int k = 0; k < 40; ++k) {
    u += g * kDt;
    r = r * math::Exp(Eigen::Vector3d(spin * kDt));
    p += u * kDt;
    q.head<3>() = p;
    q.segment<4>(3) = math::RotationToQuaternion(r);
    knots.push_back(q);
  }
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    const KnotVelocity<double> v = KnotStepVelocity(knots[k - 1], knots[k], kDt, true);
    const KnotVelocity<double> v_next = KnotStepVelocity(knots[k], knots[k + 1], kDt, true);
    ASSERT_LT((v.segment<3>(3) - spin).norm(), 1e-9);
    const Eigen::Matrix3d rk = math::QuaternionToRotation(Eigen::Vector4d(knots[k].segment<4>(3)));
    const KnotVelocity<double> a = KnotAcceleration<double>(v, v_next, kDt, true);
    const Eigen::Vector3d newton =
        a.head<3>() + v.segment<3>(3).cross(v.head<3>()) - rk.transpose() * g;
    worst = std::max(worst, newton.norm());
    EXPECT_LT(a.segment<3>(3).norm(), 1e-6);  // constant spin
  }
  EXPECT_LT(worst, 1e-8);
}

}  // namespace
}  // namespace caper::opt
