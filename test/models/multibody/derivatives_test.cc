// RNEA and ABA derivatives against central finite differences taken in the tangent space.

#include <random>

#include <gtest/gtest.h>

#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/derivatives.h"
#include "models/multibody/rnea.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <typename F>
void FiniteDifferences(const Model& model, const VectorXd& q, const VectorXd& v, F f,
                       MatrixXd& d_dq, MatrixXd& d_dv) {
  const double h = 1e-6;
  d_dq.resize(model.nv, model.nv);
  d_dv.resize(model.nv, model.nv);
  for (int k = 0; k < model.nv; ++k) {
    const VectorXd e = VectorXd::Unit(model.nv, k) * h;
    d_dq.col(k) = (f(Integrate(model, q, e), v) - f(Integrate(model, q, -e), v)) / (2 * h);
    d_dv.col(k) = (f(q, VectorXd(v + e)) - f(q, VectorXd(v - e))) / (2 * h);
  }
}

TEST(Derivatives, RneaMatchesFiniteDifferences) {
  std::mt19937 rng(21);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    DerivativeData dd(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd a = VectorXd::Random(model.nv);
    ComputeRneaDerivatives(model, dd, q, v, a);
    MatrixXd d_dq, d_dv;
    FiniteDifferences(
        model, q, v,
        [&](const VectorXd& qq, const VectorXd& vv) { return Rnea(model, data, qq, vv, a); }, d_dq,
        d_dv);
    const double scale = 1 + d_dq.lpNorm<Eigen::Infinity>();
    EXPECT_LT((dd.dtau_dq - d_dq).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
    EXPECT_LT((dd.dtau_dv - d_dv).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
  }
}

TEST(Derivatives, AbaMatchesFiniteDifferences) {
  std::mt19937 rng(22);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    DerivativeData dd(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd tau = VectorXd::Random(model.nv);
    ComputeAbaDerivatives(model, dd, q, v, tau);
    EXPECT_LT((dd.ddq - Aba(model, data, q, v, tau)).norm(), 1e-12);
    MatrixXd d_dq, d_dv;
    FiniteDifferences(
        model, q, v,
        [&](const VectorXd& qq, const VectorXd& vv) { return Aba(model, data, qq, vv, tau); }, d_dq,
        d_dv);
    const double scale = 1 + d_dq.lpNorm<Eigen::Infinity>();
    EXPECT_LT((dd.ddq_dq - d_dq).lpNorm<Eigen::Infinity>(), 1e-5 * scale);
    EXPECT_LT((dd.ddq_dv - d_dv).lpNorm<Eigen::Infinity>(), 1e-5 * scale);
    // dqdd/dtau = M^-1: columns by finite differences in tau (ABA is affine in tau).
    const VectorXd base = Aba(model, data, q, v, tau);
    for (int k = 0; k < model.nv; ++k) {
      const VectorXd column =
          Aba(model, data, q, v, VectorXd(tau + VectorXd::Unit(model.nv, k))) - base;
      EXPECT_LT((dd.Minv.col(k) - column).norm(), 1e-8 * (1 + column.norm()));
    }
  }
}

}  // namespace
}  // namespace caper::multibody
