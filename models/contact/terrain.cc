#include "models/contact/terrain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace caper::contact {

TerrainDistance SignedDistanceToBox(const TerrainBox& box, const Eigen::Vector3d& point,
                                    bool column) {
  const Eigen::Vector3d offset = point - box.center;
  // q(i) > 0: outside the slab of axis i by q(i); q(i) < 0: inside it, -q(i) from its nearer face.
  Eigen::Vector3d q = offset.cwiseAbs() - box.half_extents;
  Eigen::Vector3d sign(offset.x() < 0.0 ? -1.0 : 1.0, offset.y() < 0.0 ? -1.0 : 1.0,
                       offset.z() < 0.0 ? -1.0 : 1.0);
  if (column) {
    // Only the top face bounds a column in z.
    q.z() = point.z() - box.top();
    sign.z() = 1.0;
  }
  const Eigen::Vector3d outside = q.cwiseMax(0.0);
  const double outside_norm = outside.norm();
  if (outside_norm > 0.0) {
    return {outside_norm, sign.cwiseProduct(outside) / outside_norm};
  }
  // Inside (or on the surface): the nearest face is the slab with the largest q.
  Eigen::Index axis = 0;
  const double depth = q.maxCoeff(&axis);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal(axis) = sign(axis);
  return {depth, normal};
}

void Terrain::AddBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents) {
  if (!center.allFinite() || !half_extents.allFinite()) {
    throw std::invalid_argument("Terrain::AddBox: center and half_extents must be finite");
  }
  if (!(half_extents.minCoeff() > 0.0)) {
    throw std::invalid_argument("Terrain::AddBox: half_extents must be positive, got min " +
                                std::to_string(half_extents.minCoeff()));
  }
  boxes_.push_back({center, half_extents});
}

TerrainDistance Terrain::SignedDistance(const Eigen::Vector3d& point) const {
  TerrainDistance best{point.z(), Eigen::Vector3d::UnitZ()};
  for (const TerrainBox& box : boxes_) {
    const TerrainDistance d = SignedDistanceToBox(box, point, box.bottom() <= 0.0);
    if (d.distance < best.distance) best = d;
  }
  return best;
}

TerrainDistance Terrain::SignedDistanceToSphere(const Eigen::Vector3d& center,
                                                double radius) const {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("Terrain::SignedDistanceToSphere: radius must be >= 0, got " +
                                std::to_string(radius));
  }
  TerrainDistance d = SignedDistance(center);
  d.distance -= radius;
  return d;
}

double Terrain::HeightAt(double x, double y) const {
  double height = 0.0;
  for (const TerrainBox& box : boxes_) {
    if (std::abs(x - box.center.x()) <= box.half_extents.x() &&
        std::abs(y - box.center.y()) <= box.half_extents.y()) {
      height = std::max(height, box.top());
    }
  }
  return height;
}

}  // namespace caper::contact
