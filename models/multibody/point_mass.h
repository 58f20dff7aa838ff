#pragma once

#include <Eigen/Core>

#include "models/multibody/model.h"

namespace caper::multibody {

/// Adds a point mass `mass` (kg) at `point` (m, in body `body`'s frame) to that body's inertia:
/// its mass grows by m, its first moment by m·p and its rotational inertia about the body origin
/// by m (|p|² I − p pᵀ). A payload strapped to a robot's trunk, for example.
/// Throws std::invalid_argument if `body` is not a body of the model (1..njoints−1), or if mass is
/// negative or mass and point are not finite.
void AddPointMass(Model* model, int body, double mass, const Eigen::Vector3d& point);

}  // namespace caper::multibody
