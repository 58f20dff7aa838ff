#pragma once

#include <Eigen/Core>
#include <functional>

#include "framework/core/leaf_system.h"
#include "framework/math/cubic_hermite_trajectory.h"
#include "framework/math/piecewise_linear_trajectory.h"

namespace caper {

/// Outputs a trajectory's value and derivative at the context's time (clamped outside the
/// trajectory's time span, as the trajectory classes are).
///
/// Ports: outputs `y` and `ydot` (vector, the trajectory's dimension). Depend on time only.
class TrajectorySource final : public LeafSystem {
 public:
  explicit TrajectorySource(math::PiecewiseLinearTrajectory trajectory);
  explicit TrajectorySource(math::CubicHermiteTrajectory trajectory);

 private:
  using Evaluator = std::function<void(double, Eigen::Ref<Eigen::VectorXd>)>;
  TrajectorySource(int size, Evaluator value, Evaluator derivative);
  Evaluator value_;
  Evaluator derivative_;
};

}  // namespace caper
