#include "models/multibody/point_mass.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace caper::multibody {

void AddPointMass(Model* model, int body, double mass, const Eigen::Vector3d& point) {
  if (body < 1 || body >= model->njoints) {
    throw std::invalid_argument("AddPointMass: no body " + std::to_string(body) +
                                " (the model has " + std::to_string(model->njoints - 1) + ")");
  }
  if (!(mass >= 0.0) || !std::isfinite(mass) || !point.allFinite()) {
    throw std::invalid_argument(
        "AddPointMass: the mass must be finite and >= 0 and the point "
        "finite");
  }
  const SpatialInertia& inertia = model->inertia[body];
  const Eigen::Matrix3d point_inertia =
      mass * (point.squaredNorm() * Eigen::Matrix3d::Identity() - point * point.transpose());
  model->inertia[body] =
      SpatialInertia(inertia.mass() + mass, inertia.first_moment() + mass * point,
                     inertia.rotational() + point_inertia);
}

}  // namespace caper::multibody
