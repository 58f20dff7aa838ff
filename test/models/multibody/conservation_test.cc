// The free-flying A1 without gravity or damping: energy and world-frame spatial momentum are
// conserved along the ABA dynamics, integrated with a plain RK4 on the configuration manifold
// (tangent-space stages, h = 0.1 ms, 1 s).

#include <random>

#include <gtest/gtest.h>

#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "models/multibody/kinematics.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::VectorXd;

Vector6<double> WorldMomentum(const Model& model, Data& data, const VectorXd& q,
                              const VectorXd& v) {
  ForwardKinematics(model, data, q, v);
  Vector6<double> momentum = Vector6<double>::Zero();
  for (int i = 1; i < model.njoints; ++i) {
    momentum += data.oMi[i].ActForce(model.inertia[i].Apply(data.v[i]));
  }
  return momentum;
}

double Energy(const Model& model, Data& data, const VectorXd& q, const VectorXd& v) {
  return 0.5 * v.dot(Crba(model, data, q) * v);
}

TEST(Conservation, FreeFlyingA1ConservesEnergyAndMomentum) {
  Model model = ModelFromUrdfFile(testing::A1Path());
  model.gravity.setZero();
  Data data(model);
  std::mt19937 rng(31);
  VectorXd q = RandomConfiguration(model, rng);
  VectorXd v = VectorXd::Random(model.nv);
  const VectorXd tau = VectorXd::Zero(model.nv);
  const double energy0 = Energy(model, data, q, v);
  const Vector6<double> momentum0 = WorldMomentum(model, data, q, v);
  const double h = 1e-4;
  auto accel = [&](const VectorXd& qq, const VectorXd& vv) -> VectorXd {
    return Aba(model, data, qq, vv, tau);
  };
  for (int step = 0; step < 10000; ++step) {
    const VectorXd a1 = accel(q, v);
    const VectorXd v2 = v + 0.5 * h * a1;
    const VectorXd q2 = Integrate(model, q, v, 0.5 * h);
    const VectorXd a2 = accel(q2, v2);
    const VectorXd v3 = v + 0.5 * h * a2;
    const VectorXd q3 = Integrate(model, q, v2, 0.5 * h);
    const VectorXd a3 = accel(q3, v3);
    const VectorXd v4 = v + h * a3;
    const VectorXd q4 = Integrate(model, q, v3, h);
    const VectorXd a4 = accel(q4, v4);
    q = Integrate(model, q, (v + 2 * v2 + 2 * v3 + v4) / 6, h);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  const double energy1 = Energy(model, data, q, v);
  const Vector6<double> momentum1 = WorldMomentum(model, data, q, v);
  EXPECT_LT(std::abs(energy1 - energy0), 1e-6 * energy0);
  EXPECT_LT((momentum1 - momentum0).norm(), 1e-6 * momentum0.norm());
}

}  // namespace
}  // namespace caper::multibody
