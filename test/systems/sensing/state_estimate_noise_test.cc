#include "systems/sensing/state_estimate_noise.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/math/so3.h"

namespace caper {
namespace {

constexpr int kJoints = 12;

// The noise block's output at `draws` successive draws, for a fixed true state x.
std::vector<Eigen::VectorXd> Samples(const StateNoiseSigmas& sigmas, std::uint64_t seed,
                                     const Eigen::VectorXd& x, int draws) {
  const StateEstimateNoise noise(JointStateLayout::FloatingBase(kJoints), sigmas, 1e-3, seed);
  auto context = noise.CreateDefaultContext();
  noise.get_input_port(0).FixValue(context.get(), x);
  const LeafEvent& draw = noise.periodic_events().at(0).event;
  LeafState next;
  next.discrete = context->as_leaf().get_discrete_values();
  next.abstract.push_back(context->as_leaf().get_abstract_state(0).Clone());
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < draws; ++i) {
    draw.unrestricted_update(*context, &next);
    context->as_leaf().SwapDiscreteValues(&next.discrete);
    context->as_leaf().get_mutable_abstract_state(0).SetFrom(*next.abstract[0]);
    next.discrete = context->as_leaf().get_discrete_values();
    out.push_back(noise.get_output_port(0).EvalVector(*context));
  }
  return out;
}

Eigen::VectorXd TrueState() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(7 + kJoints + 6 + kJoints);
  x.head<3>() << 0.1, -0.2, 0.3;
  x.segment<4>(3) = Eigen::Vector4d(0.1, 0.2, -0.3, 0.9).normalized();
  for (int j = 0; j < kJoints; ++j) x[7 + j] = 0.1 * j;
  x.tail(6 + kJoints).setLinSpaced(-1.0, 1.0);
  return x;
}

TEST(StateEstimateNoise, SampleStatisticsMatchTheSigmas) {
  StateNoiseSigmas sigmas;
  sigmas.base_position = 0.01;
  sigmas.base_rotation = 0.02;
  sigmas.base_linear_velocity = 0.05;
  sigmas.base_angular_velocity = 0.07;
  sigmas.joint_position = 0.005;
  sigmas.joint_velocity = 0.1;
  const Eigen::VectorXd x = TrueState();
  constexpr int kDraws = 20000;
  const std::vector<Eigen::VectorXd> y = Samples(sigmas, 7, x, kDraws);
  // Each component's error: a linear one by subtraction, the rotation by Log(Rᵀ R̂).
  const auto error = [&](const Eigen::VectorXd& s) {
    Eigen::VectorXd e(6 + kJoints + 6 + kJoints);
    e.head<3>() = s.head<3>() - x.head<3>();
    e.segment<3>(3) = math::Log(Eigen::Matrix3d(math::QuaternionToRotation(x.segment<4>(3)).transpose() *
                                                math::QuaternionToRotation(s.segment<4>(3))));
    e.segment(6, kJoints) = s.segment(7, kJoints) - x.segment(7, kJoints);
    e.tail(6 + kJoints) = s.tail(6 + kJoints) - x.tail(6 + kJoints);
    return e;
  };
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(12 + 2 * kJoints);
  Eigen::VectorXd square = mean;
  for (const Eigen::VectorXd& s : y) {
    const Eigen::VectorXd e = error(s);
    mean += e;
    square += e.cwiseAbs2();
    EXPECT_NEAR(s.segment<4>(3).norm(), 1.0, 1e-12);  // a unit quaternion
  }
  mean /= kDraws;
  const Eigen::VectorXd sigma = (square / kDraws - mean.cwiseAbs2()).cwiseSqrt();
  Eigen::VectorXd expected(12 + 2 * kJoints);
  expected << Eigen::Vector3d::Constant(sigmas.base_position),
      Eigen::Vector3d::Constant(sigmas.base_rotation),
      Eigen::VectorXd::Constant(kJoints, sigmas.joint_position),
      Eigen::Vector3d::Constant(sigmas.base_linear_velocity),
      Eigen::Vector3d::Constant(sigmas.base_angular_velocity),
      Eigen::VectorXd::Constant(kJoints, sigmas.joint_velocity);
  for (int i = 0; i < expected.size(); ++i) {
    // 20000 draws: the sample sigma is within 3 % and the mean within 4 standard errors.
    EXPECT_NEAR(sigma[i] / expected[i], 1.0, 0.03) << "component " << i;
    EXPECT_LT(std::abs(mean[i]), 4.0 * expected[i] / std::sqrt(kDraws)) << "component " << i;
  }
}

TEST(StateEstimateNoise, TheSameSeedGivesTheSameNoiseAndZeroSigmasNone) {
  StateNoiseSigmas sigmas;
  sigmas.joint_velocity = 0.1;
  const Eigen::VectorXd x = TrueState();
  const auto a = Samples(sigmas, 3, x, 5), b = Samples(sigmas, 3, x, 5),
             c = Samples(sigmas, 4, x, 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a[i], b[i]);
    EXPECT_NE(a[i], c[i]);
    // Only the joint velocities are noisy (the quaternion passes through R̂ = R Exp(0): 1 ulp).
    EXPECT_LT((a[i].head(7 + kJoints + 6) - x.head(7 + kJoints + 6)).cwiseAbs().maxCoeff(),
              1e-15);
    EXPECT_NE(a[i].tail(kJoints), x.tail(kJoints));
  }
  for (const Eigen::VectorXd& s : Samples(StateNoiseSigmas{}, 1, x, 3)) {
    EXPECT_LT((s - x).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(StateEstimateNoise, ANegativeSigmaIsNamed) {
  StateNoiseSigmas sigmas;
  sigmas.base_position = -1.0;
  EXPECT_THAT([&] { StateEstimateNoise(JointStateLayout::FloatingBase(12), sigmas, 1e-3, 1); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("a sigma must be finite and >= 0")));
}

}  // namespace
}  // namespace caper
