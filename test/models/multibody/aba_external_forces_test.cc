// ABA with external body forces against inverse dynamics: with qdd = Aba(q, v, tau, fext),
// Rnea(q, v, qdd) - sum_i J_i^T fext_i = tau, J_i body i's Jacobian in its own frame.

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/rnea.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::VectorXd;

TEST(AbaExternalForces, MatchesRneaMinusJacobianTransposeForces) {
  std::mt19937 rng(7);
  for (Model model : testing::TestModels()) {
    // One frame at each body's origin, for its Jacobian.
    const int first_body_frame = static_cast<int>(model.frames.size());
    for (int i = 1; i < model.njoints; ++i) {
      model.frames.push_back(Frame{"body_origin_" + std::to_string(i), i, SE3::Identity()});
    }
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q = RandomConfiguration(model, rng);
      const VectorXd v = VectorXd::Random(model.nv);
      const VectorXd tau = VectorXd::Random(model.nv) * 5.0;
      std::vector<Vector6<double>> fext(model.njoints, Vector6<double>::Zero());
      for (int i = 1; i < model.njoints; ++i) fext[i] = Vector6<double>::Random() * 10.0;
      fext[0] = Vector6<double>::Constant(1e3);  // the world's entry is ignored
      const VectorXd qdd = Aba(model, data, q, v, tau, fext);

      VectorXd generalized_external = VectorXd::Zero(model.nv);
      ForwardKinematics(model, data, q);
      Matrix6X<double> jacobian(6, model.nv);
      for (int i = 1; i < model.njoints; ++i) {
        FrameJacobian(model, data, first_body_frame + i - 1, ReferenceFrame::kLocal, jacobian);
        generalized_external += jacobian.transpose() * fext[i];
      }
      const VectorXd residual = Rnea(model, data, q, v, qdd) - generalized_external - tau;
      EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + qdd.lpNorm<Eigen::Infinity>()))
          << "model with " << model.njoints << " joints, trial " << trial;
    }
  }
}

TEST(AbaExternalForces, ZeroForcesReproduceTheOriginalAba) {
  const Model model = ModelFromUrdfFile(testing::A1Path());
  Data data(model);
  std::mt19937 rng(3);
  const VectorXd q = RandomConfiguration(model, rng);
  const VectorXd v = VectorXd::Random(model.nv);
  const VectorXd tau = VectorXd::Random(model.nv);
  const VectorXd without = Aba(model, data, q, v, tau);
  const std::vector<Vector6<double>> zero(model.njoints, Vector6<double>::Zero());
  const VectorXd with = Aba(model, data, q, v, tau, zero);
  EXPECT_EQ((without - with).lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace caper::multibody
