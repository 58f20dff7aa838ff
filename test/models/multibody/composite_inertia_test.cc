// CompositeRigidBodyInertia against a direct sum over bodies (parallel-axis theorem, no spatial
// algebra) and against CRBA's root composite inertia.

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "models/multibody/composite_inertia.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Mass, COM and inertia about the COM in frame B (placement oMb), summing body by body.
CompositeInertia SumOverBodies(const Model& model, const Data& data, const SE3& oMb) {
  CompositeInertia out;
  Vector3d moment = Vector3d::Zero();
  for (int i = 1; i < model.njoints; ++i) {
    const SE3 bMi = oMb.InverseTimes(data.oMi[i]);
    out.mass += model.inertia[i].mass();
    moment += model.inertia[i].mass() * bMi.ActPoint(model.inertia[i].com());
  }
  out.com = moment / out.mass;
  for (int i = 1; i < model.njoints; ++i) {
    const SE3 bMi = oMb.InverseTimes(data.oMi[i]);
    const Matrix3d& r = bMi.rotation();
    const Vector3d d = bMi.ActPoint(model.inertia[i].com()) - out.com;
    out.inertia_about_com +=
        r * model.inertia[i].InertiaAboutCom() * r.transpose() +
        model.inertia[i].mass() * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

TEST(CompositeInertia, MatchesSumOverBodies) {
  std::mt19937 rng(41);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    for (int sample = 0; sample < 3; ++sample) {
      const Eigen::VectorXd q = RandomConfiguration(model, rng);
      const CompositeInertia composite = CompositeRigidBodyInertia(model, data, q);
      const SE3 base = model.floating_base ? data.oMi[1] : SE3::Identity();
      const CompositeInertia expected = SumOverBodies(model, data, base);
      EXPECT_NEAR(composite.mass, model.TotalMass(), 1e-12);
      EXPECT_NEAR(composite.mass, expected.mass, 1e-12);
      EXPECT_LT((composite.com - expected.com).norm(), 1e-12);
      EXPECT_LT((composite.inertia_about_com - expected.inertia_about_com).norm(),
                1e-11 * (1 + expected.inertia_about_com.norm()));
      // Symmetric positive definite.
      EXPECT_LT((composite.inertia_about_com - composite.inertia_about_com.transpose()).norm(),
                1e-12);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix3d>(composite.inertia_about_com)
                    .eigenvalues()
                    .minCoeff(),
                0);
    }
  }
}

TEST(CompositeInertia, FloatingBaseMatchesCrbaRootAndIgnoresBasePose) {
  const Model model = ModelFromUrdfFile(testing::A1Path());
  Data data(model);
  std::mt19937 rng(42);
  const Eigen::VectorXd q = RandomConfiguration(model, rng);
  const CompositeInertia composite = CompositeRigidBodyInertia(model, data, q);
  Crba(model, data, q);  // data.Ycrb[1]: the whole robot's inertia in the trunk frame
  const SpatialInertia& root = data.Ycrb[1];
  EXPECT_NEAR(root.mass(), composite.mass, 1e-12);
  EXPECT_LT((root.first_moment() - composite.spatial.first_moment()).norm(), 1e-12);
  EXPECT_LT((root.rotational() - composite.spatial.rotational()).norm(), 1e-12);
  // Another base pose, the same joint angles: the same result in the base frame.
  Eigen::VectorXd moved = RandomConfiguration(model, rng);
  moved.tail(model.nq - 7) = q.tail(model.nq - 7);
  const CompositeInertia again = CompositeRigidBodyInertia(model, data, moved);
  EXPECT_LT((again.com - composite.com).norm(), 1e-12);
  EXPECT_LT((again.inertia_about_com - composite.inertia_about_com).norm(), 1e-12);
}

}  // namespace
}  // namespace caper::multibody
