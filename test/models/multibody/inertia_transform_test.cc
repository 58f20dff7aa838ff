// The inertia transform ABA accumulates with (SE3::AddActInertiaMatrix) against its definition,
// X^T-style T M T^T with T = [[R, 0], [P R, R]] written out (SE3::ActInertiaMatrix), and against
// the change of frame of a spatial inertia (SpatialInertia::Matrix of the moved body).

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "models/multibody/se3.h"
#include "models/multibody/spatial_inertia.h"

namespace caper::multibody {
namespace {

TEST(InertiaTransform, AddActInertiaMatrixAddsActInertiaMatrix) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d rotation =
        Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    const SE3 x(rotation, Eigen::Vector3d(u(rng), u(rng), u(rng)));
    Matrix6<double> m = Matrix6<double>::Random();
    m = m * m.transpose() + Matrix6<double>::Identity();  // symmetric positive definite
    Matrix6<double> out = Matrix6<double>::Random();
    const Matrix6<double> expected = out + x.ActInertiaMatrix(m);
    x.AddActInertiaMatrix(m, &out);
    EXPECT_LT((out - expected).cwiseAbs().maxCoeff(), 1e-12);
    // A rigid body's inertia seen from the parent frame is the transform of its own.
    const SpatialInertia body = SpatialInertia::FromMassComInertia(
        1.7, Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.1, Eigen::Matrix3d::Identity() * 0.02);
    Matrix6<double> moved = Matrix6<double>::Zero();
    x.AddActInertiaMatrix(body.Matrix(), &moved);
    EXPECT_LT((moved - body.Transformed(x).Matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// The plane-rotation form for a rotation about x, y or z gives the general transform.
TEST(InertiaTransform, AboutAPrincipalAxisItAddsTheSameAsTheGeneralForm) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 3; ++k) {
    for (int trial = 0; trial < 5; ++trial) {
      const SE3 x(Eigen::AngleAxisd(u(rng), Eigen::Vector3d::Unit(k)).toRotationMatrix(),
                  Eigen::Vector3d(u(rng), u(rng), u(rng)));
      Matrix6<double> m = Matrix6<double>::Random();
      m = m * m.transpose();
      Matrix6<double> general = Matrix6<double>::Random(), about_axis = general;
      x.AddActInertiaMatrix(m, &general);
      x.AddActInertiaMatrixAboutAxis(k, m, &about_axis);
      EXPECT_LT((about_axis - general).cwiseAbs().maxCoeff(), 1e-12) << "axis " << k;
    }
  }
}

}  // namespace
}  // namespace caper::multibody
