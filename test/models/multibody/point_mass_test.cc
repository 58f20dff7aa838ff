#include "models/multibody/point_mass.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "models/multibody/center_of_mass.h"
#include "models/multibody/composite_inertia.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

TEST(AddPointMass, TheMassAndTheCenterOfMassMoveAsAPointMassSays) {
  const Model model = ModelFromUrdfFile(testing::A1Path());
  Model loaded = model;
  const Eigen::Vector3d point(0.05, -0.02, 0.01);
  AddPointMass(&loaded, 1, 1.5, point);
  EXPECT_NEAR(loaded.TotalMass(), model.TotalMass() + 1.5, 1e-12);
  // The whole-body COM: the mass-weighted mean of the old COM and the point (in the world: the
  // base at the identity).
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  Data data(model), loaded_data(loaded);
  const Eigen::Vector3d com = CenterOfMass(model, data, q);
  const Eigen::Vector3d expected = (model.TotalMass() * com + 1.5 * point) / loaded.TotalMass();
  EXPECT_LT((CenterOfMass(loaded, loaded_data, q) - expected).norm(), 1e-12);
  // The rotational inertia about the body origin grows by m (|p|² I − p pᵀ).
  const Eigen::Matrix3d added = loaded.inertia[1].rotational() - model.inertia[1].rotational();
  const Eigen::Matrix3d parallel =
      1.5 * (point.squaredNorm() * Eigen::Matrix3d::Identity() - point * point.transpose());
  EXPECT_LT((added - parallel).norm(), 1e-12);
}

TEST(AddPointMass, ABodyThatIsNotThereIsNamed) {
  Model model = ModelFromUrdfFile(testing::A1Path());
  EXPECT_THAT([&] { AddPointMass(&model, 0, 1.0, Eigen::Vector3d::Zero()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("no body 0")));
  EXPECT_THROW(AddPointMass(&model, 1, -1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace caper::multibody
