// RNEA and ABA derivatives: the analytic ones against the AutoDiff ones (to 1e-9) and both
// against central finite differences taken in the tangent space.

#include <random>

#include <gtest/gtest.h>

#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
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

double Scale(const MatrixXd& m) { return 1 + m.lpNorm<Eigen::Infinity>(); }

TEST(Derivatives, AnalyticRneaMatchesAutoDiff) {
  std::mt19937 rng(23);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    DerivativeData analytic(model), autodiff(model);
    for (int sample = 0; sample < 4; ++sample) {
      const VectorXd q = RandomConfiguration(model, rng);
      const VectorXd v = 2 * VectorXd::Random(model.nv);
      const VectorXd a = 5 * VectorXd::Random(model.nv);
      ComputeRneaDerivatives(model, analytic, q, v, a);
      ComputeRneaDerivativesAutoDiff(model, autodiff, q, v, a);
      EXPECT_LT((analytic.dtau_dq - autodiff.dtau_dq).lpNorm<Eigen::Infinity>(),
                1e-9 * Scale(autodiff.dtau_dq))
          << "nv " << model.nv << " sample " << sample;
      EXPECT_LT((analytic.dtau_dv - autodiff.dtau_dv).lpNorm<Eigen::Infinity>(),
                1e-9 * Scale(autodiff.dtau_dv))
          << "nv " << model.nv << " sample " << sample;
      // The by-products: tau and M.
      EXPECT_LT((analytic.workspace.tau - Rnea(model, data, q, v, a)).norm(),
                1e-10 * (1 + data.tau.norm()));
      EXPECT_LT((analytic.workspace.M - Crba(model, data, q)).lpNorm<Eigen::Infinity>(),
                1e-10 * Scale(data.M));
    }
  }
}

TEST(Derivatives, AnalyticRneaWithoutGravityOrVelocity) {
  // Special cases where whole terms vanish: at v = 0 dtau/dv = 0; with zero gravity, v = 0 and a =
  // 0 the torque is identically zero, hence so is dtau/dq.
  std::mt19937 rng(24);
  for (Model model : testing::TestModels()) {
    DerivativeData dd(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd zero = VectorXd::Zero(model.nv);
    ComputeRneaDerivatives(model, dd, q, zero, VectorXd::Random(model.nv));
    EXPECT_LT(dd.dtau_dv.lpNorm<Eigen::Infinity>(), 1e-12);
    model.gravity.setZero();
    ComputeRneaDerivatives(model, dd, q, zero, zero);
    EXPECT_LT(dd.dtau_dq.lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

TEST(Derivatives, AnalyticAbaMatchesAutoDiff) {
  std::mt19937 rng(25);
  for (const Model& model : testing::TestModels()) {
    DerivativeData analytic(model), autodiff(model);
    for (int sample = 0; sample < 3; ++sample) {
      const VectorXd q = RandomConfiguration(model, rng);
      const VectorXd v = 2 * VectorXd::Random(model.nv);
      const VectorXd tau = 5 * VectorXd::Random(model.nv);
      ComputeAbaDerivatives(model, analytic, q, v, tau);
      ComputeAbaDerivativesAutoDiff(model, autodiff, q, v, tau);
      EXPECT_LT((analytic.ddq - autodiff.ddq).norm(), 1e-12 * (1 + autodiff.ddq.norm()));
      EXPECT_LT((analytic.Minv - autodiff.Minv).lpNorm<Eigen::Infinity>(),
                1e-9 * Scale(autodiff.Minv));
      EXPECT_LT((analytic.ddq_dq - autodiff.ddq_dq).lpNorm<Eigen::Infinity>(),
                1e-9 * Scale(autodiff.ddq_dq))
          << "nv " << model.nv << " sample " << sample;
      EXPECT_LT((analytic.ddq_dv - autodiff.ddq_dv).lpNorm<Eigen::Infinity>(),
                1e-9 * Scale(autodiff.ddq_dv))
          << "nv " << model.nv << " sample " << sample;
    }
  }
}

TEST(Derivatives, AutoDiffRneaMatchesFiniteDifferences) {
  // The reference itself is checked independently.
  std::mt19937 rng(26);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    DerivativeData dd(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd a = VectorXd::Random(model.nv);
    ComputeRneaDerivativesAutoDiff(model, dd, q, v, a);
    MatrixXd d_dq, d_dv;
    FiniteDifferences(
        model, q, v,
        [&](const VectorXd& qq, const VectorXd& vv) { return Rnea(model, data, qq, vv, a); }, d_dq,
        d_dv);
    EXPECT_LT((dd.dtau_dq - d_dq).lpNorm<Eigen::Infinity>(), 1e-6 * Scale(d_dq));
    EXPECT_LT((dd.dtau_dv - d_dv).lpNorm<Eigen::Infinity>(), 1e-6 * Scale(d_dq));
  }
}

}  // namespace
}  // namespace caper::multibody
