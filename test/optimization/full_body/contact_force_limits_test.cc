// The friction octagon against the cone it is inscribed in: every force it admits is inside the
// cone, it admits the cone's whole μ along ±x and ±y, and it keeps within cos(π/8) of the cone
// elsewhere; the paper's pyramid admitted √2 μ at its corners.

#include "optimization/full_body/contact_force_limits.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace caper::opt {
namespace {

double MaxRow(const FrictionPolygon& polygon, const Eigen::Vector3d& f) {
  Eigen::Matrix<double, 8, 1> y;
  polygon(f, y);
  return y.maxCoeff();
}

TEST(FrictionPolygonTest, AdmitsOnlyForcesInsideTheCone) {
  const FrictionPolygon polygon{0.45};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int admitted = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d f(100.0 * u(rng), 100.0 * u(rng), 100.0 + 100.0 * u(rng));
    if (MaxRow(polygon, f) <= 0.0) {
      ++admitted;
      EXPECT_LE(f.head<2>().norm(), 0.45 * f.z() * (1.0 + 1e-12)) << f.transpose();
    }
    // Inside the inscribed circle: admitted.
    if (f.head<2>().norm() <= 0.45 * std::cos(std::numbers::pi / 8) * f.z() * (1.0 - 1e-12)) {
      EXPECT_LE(MaxRow(polygon, f), 0.0) << f.transpose();
    }
  }
  EXPECT_GT(admitted, 1000);
}

TEST(FrictionPolygonTest, VerticesOnTheAxesAndTheSidesWithinCosPiOverEight) {
  const FrictionPolygon polygon{0.6};
  const double fz = 200.0;
  for (const Eigen::Vector2d& axis : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, -1)}) {
    Eigen::Vector3d f(0.0, 0.0, fz);
    f.head<2>() = 0.6 * fz * axis;
    EXPECT_NEAR(MaxRow(polygon, f), 0.0, 1e-9);  // a vertex: on the cone
  }
  // Between the axes the polygon's boundary is a side: at 22.5° from x it is cos(π/8) μ out.
  const double angle = std::numbers::pi / 8;
  const Eigen::Vector3d side(std::cos(angle), std::sin(angle), 0.0);
  const Eigen::Vector3d f = 0.6 * std::cos(angle) * fz * side + Eigen::Vector3d(0.0, 0.0, fz);
  EXPECT_NEAR(MaxRow(polygon, f), 0.0, 1e-9);
  // The pyramid's corner, |F_x| = |F_y| = μ F_z: outside the cone and outside the polygon.
  EXPECT_GT(MaxRow(polygon, Eigen::Vector3d(0.6 * fz, 0.6 * fz, fz)), 0.0);
  // Clamped: scaled into the inscribed circle, F_z kept; inside forces unchanged.
  const Eigen::Vector3d clamped = polygon.Clamped(Eigen::Vector3d(0.6 * fz, 0.6 * fz, fz));
  EXPECT_NEAR(clamped.head<2>().norm(), 0.6 * std::cos(angle) * fz, 1e-9);
  EXPECT_EQ(clamped.z(), fz);
  EXPECT_LE(MaxRow(polygon, clamped), 1e-9);
  EXPECT_EQ(polygon.Clamped(Eigen::Vector3d(1.0, 2.0, fz)), Eigen::Vector3d(1.0, 2.0, fz));
}

}  // namespace
}  // namespace caper::opt
