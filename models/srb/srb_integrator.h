#pragma once

#include <Eigen/Core>

#include "models/srb/srb_model.h"

namespace caper::srb {

// State of the single rigid body: R body-to-world, p the COM and v = ṗ in world coordinates (m,
// m/s), Ω the angular velocity in body coordinates (rad/s).
struct SrbState {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

// One step of length dt (s) of eqs. (1a)-(1c) with the foot forces and foot positions (3 x n_s,
// world coordinates) held constant over the step, e.g. to re-integrate an optimizer's solution.
//
// Method: classical RK4 on (θ, p, v, Ω), where R(t) = R_k·Exp(θ(t)) with θ(0) = 0 and
//   θ̇ = dexp⁻¹_θ(Ω) ≈ Ω + ½ θ × Ω + (1/12) θ × (θ × Ω)
// (Munthe-Kaas; the series truncated after θ² keeps fourth order). Then R_{k+1} = R_k·Exp(θ(dt)),
// which stays on SO(3) to rounding. Fourth-order accurate in dt for every state component.
// Allocation-free. Throws std::invalid_argument if dt is not positive and finite or the force and
// foot matrices differ in size.
SrbState IntegrateSrbStep(const SrbModel<double>& model, const SrbState& state,
                          const Eigen::Ref<const Eigen::Matrix3Xd>& forces,
                          const Eigen::Ref<const Eigen::Matrix3Xd>& foot_positions, double dt);

}  // namespace caper::srb
