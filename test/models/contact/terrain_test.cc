#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "models/contact/terrain.h"

namespace caper::contact {
namespace {

// A 0.3 m platform standing on the ground and a box floating above it.
Terrain MakeTerrain() {
  Terrain terrain;
  terrain.AddBox({1.0, 0.0, 0.15}, {0.2, 0.3, 0.15});
  terrain.AddBox({0.0, 2.0, 1.0}, {0.1, 0.1, 0.1});
  return terrain;
}

void ExpectDistance(const Terrain& terrain, const Eigen::Vector3d& point, double distance,
                    const Eigen::Vector3d& normal) {
  const TerrainDistance d = terrain.SignedDistance(point);
  EXPECT_NEAR(d.distance, distance, 1e-12) << "at " << point.transpose();
  EXPECT_TRUE(d.normal.isApprox(normal.normalized(), 1e-12))
      << "at " << point.transpose() << ": normal " << d.normal.transpose();
}

TEST(TerrainTest, GroundPlane) {
  const Terrain terrain;
  ExpectDistance(terrain, {3, -2, 0.4}, 0.4, {0, 0, 1});
  ExpectDistance(terrain, {3, -2, -0.01}, -0.01, {0, 0, 1});
  EXPECT_EQ(terrain.HeightAt(5, 5), 0.0);
}

TEST(TerrainTest, PlatformHandValues) {
  const Terrain terrain = MakeTerrain();
  ExpectDistance(terrain, {1.0, 0.0, 0.5}, 0.2, {0, 0, 1});              // above the top
  ExpectDistance(terrain, {1.0, 0.1, 0.3}, 0.0, {0, 0, 1});              // on the top
  ExpectDistance(terrain, {1.0, 0.0, 0.25}, -0.05, {0, 0, 1});           // inside, near the top
  ExpectDistance(terrain, {0.7, 0.0, 0.2}, 0.1, {-1, 0, 0});             // beside the rear face
  ExpectDistance(terrain, {1.3, 0.0, 0.4}, std::sqrt(0.02), {1, 0, 1});  // off the top edge
  ExpectDistance(terrain, {1.3, 0.4, 0.4}, std::sqrt(0.03), {1, 1, 1});  // off the top corner
  // Inside near the buried bottom: the nearest real surface is the side, not the bottom face.
  ExpectDistance(terrain, {1.17, 0.0, 0.02}, -0.03, {1, 0, 0});
  // Low beside the platform the ground is nearer than the side face.
  ExpectDistance(terrain, {0.7, 0.0, 0.05}, 0.05, {0, 0, 1});
}

TEST(TerrainTest, FloatingBoxHasABottom) {
  const Terrain terrain = MakeTerrain();
  ExpectDistance(terrain, {0.0, 2.0, 0.85}, 0.05, {0, 0, -1});
  ExpectDistance(terrain, {0.0, 2.0, 0.97}, -0.07, {0, 0, -1});
  ExpectDistance(terrain, {0.2, 2.2, 1.2}, std::sqrt(0.03), {1, 1, 1});
}

TEST(TerrainTest, SphereDistanceSubtractsRadius) {
  const Terrain terrain = MakeTerrain();
  const TerrainDistance d = terrain.SignedDistanceToSphere({1.0, 0.0, 0.31}, 0.02);
  EXPECT_NEAR(d.distance, -0.01, 1e-12);
  EXPECT_TRUE(d.normal.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_THROW(terrain.SignedDistanceToSphere({0, 0, 0}, -0.1), std::invalid_argument);
}

TEST(TerrainTest, HeightUnderPoints) {
  const Terrain terrain = MakeTerrain();
  EXPECT_DOUBLE_EQ(terrain.HeightAt(1.0, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(terrain.HeightAt(1.2, 0.3), 0.3);  // edge belongs to the platform
  EXPECT_DOUBLE_EQ(terrain.HeightAt(1.21, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(terrain.HeightAt(0.05, 2.05), 1.1);
}

TEST(TerrainTest, NormalIsTheGradientOfTheDistance) {
  const Terrain terrain = MakeTerrain();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.4, 1.6);
  std::uniform_real_distribution<double> y(-0.6, 0.6);
  std::uniform_real_distribution<double> z(-0.05, 0.6);
  const double h = 1e-7;
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const TerrainDistance d = terrain.SignedDistance(p);
    Eigen::Vector3d gradient;
    bool smooth = true;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      step(k) = h;
      const TerrainDistance plus = terrain.SignedDistance(p + step);
      const TerrainDistance minus = terrain.SignedDistance(p - step);
      // A ridge flips the normal by O(1); off an edge it only turns by O(h).
      smooth = smooth && (plus.normal - d.normal).norm() < 1e-3 &&
               (minus.normal - d.normal).norm() < 1e-3;
      gradient(k) = (plus.distance - minus.distance) / (2 * h);
    }
    if (!smooth) continue;  // on a ridge of the distance field
    EXPECT_NEAR((gradient - d.normal).norm(), 0.0, 1e-6) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 350);
}

TEST(TerrainTest, RejectsBadBoxes) {
  Terrain terrain;
  EXPECT_THROW(terrain.AddBox({0, 0, 0}, {0.1, 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(terrain.AddBox({0, 0, NAN}, {0.1, 0.1, 0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace caper::contact
