#pragma once

#include <vector>

#include <Eigen/Core>

namespace caper::contact {

// An axis-aligned box of terrain, in world coordinates (m): centre and half extents (all > 0).
struct TerrainBox {
  Eigen::Vector3d center;
  Eigen::Vector3d half_extents;

  double top() const { return center.z() + half_extents.z(); }
  double bottom() const { return center.z() - half_extents.z(); }
};

// Signed distance from a point (or a sphere's surface) to the terrain, in m: positive outside,
// negative inside (then -distance is the penetration depth). normal is the unit outward normal of
// the terrain at the closest feature: the direction in which the distance grows fastest.
struct TerrainDistance {
  double distance;
  Eigen::Vector3d normal;
};

// The ground: the solid half-space z <= 0 plus axis-aligned boxes (the platforms the robot jumps
// off and onto). World frame z up, units m.
//
// A box whose bottom is at or below z = 0 stands on the ground: its bottom face is buried and is
// not a surface, so the box acts as a column z <= top() over its footprint (a foot inside it near
// its bottom is pushed up or sideways, never down into the ground). A box entirely above z = 0
// floats and has all six faces.
//
// The terrain is the union of the solids; its signed distance is the minimum over the pieces.
// That is exact outside the terrain; inside, it is the deepest penetration into any single piece
// (where pieces overlap, the true depth can be larger). Queries do not allocate.
class Terrain {
 public:
  // Ground plane only.
  Terrain() = default;

  // Throws std::invalid_argument if a coordinate is not finite or a half extent is not positive.
  void AddBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents);

  const std::vector<TerrainBox>& boxes() const { return boxes_; }

  // Signed distance of `point` and the outward normal there.
  TerrainDistance SignedDistance(const Eigen::Vector3d& point) const;

  // Signed distance of a sphere (centre, radius >= 0): SignedDistance(center) - radius, same
  // normal. Throws std::invalid_argument if radius is negative or not finite.
  TerrainDistance SignedDistanceToSphere(const Eigen::Vector3d& center, double radius) const;

  // Height of the terrain's top surface at (x, y): the highest box top whose footprint contains
  // (x, y) (edges included), or 0 for bare ground. A floating box counts by its top too.
  double HeightAt(double x, double y) const;

 private:
  std::vector<TerrainBox> boxes_;
};

// Signed distance and outward normal of `point` to one box (exact box SDF), treating the box as a
// column without a bottom face when `column` is true.
TerrainDistance SignedDistanceToBox(const TerrainBox& box, const Eigen::Vector3d& point,
                                    bool column);

}  // namespace caper::contact
