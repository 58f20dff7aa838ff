#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "framework/core/leaf_system.h"
#include "systems/controllers/joint_pd_controller.h"

namespace caper {

/// Standard deviations of StateEstimateNoise, per component (0: exact).
struct StateNoiseSigmas {
  double base_position = 0.0;          ///< m, each world axis
  double base_rotation = 0.0;          ///< rad, each axis of a body-frame rotation vector
  double base_linear_velocity = 0.0;   ///< m/s, each base-frame axis
  double base_angular_velocity = 0.0;  ///< rad/s, each base-frame axis
  double joint_position = 0.0;         ///< rad (or m)
  double joint_velocity = 0.0;         ///< rad/s (or m/s)
};

/// What the controllers read of the robot's state: the true state [q; v] with Gaussian noise, as
/// an encoder and a state estimator would report it. The noise is drawn every `period` from a
/// generator seeded with `seed` and held in between (white at that rate), independent per
/// component:
///   p̂ = p + n_p,  R̂ = R Exp(n_R),  q̂_j = q_j + n_q,  v̂ = v + n_v,  ω̂ = ω + n_ω,  q̂̇_j = q̇_j + n_q̇,
/// so the noise is in what is sensed, never in the plant's state. The generator is abstract state
/// of the context: the same seed gives the same noise, in any context.
///
/// Ports: input `u` (vector, nq + nv: the true state), output `y` (vector, nq + nv: the sensed
/// state; a direct feedthrough of `u`).
/// Throws: std::invalid_argument if a sigma is negative or not finite, or if the layout has no
/// floating base with a quaternion (joint_position_offset 7, joint_velocity_offset 6).
class StateEstimateNoise final : public LeafSystem {
 public:
  StateEstimateNoise(const JointStateLayout& layout, const StateNoiseSigmas& sigmas, double period,
                     std::uint64_t seed);

  const StateNoiseSigmas& sigmas() const { return sigmas_; }

 private:
  void Draw(const Context& context, LeafState* next) const;
  void CalcSensed(const Context& context, Eigen::VectorXd* y) const;
  JointStateLayout layout_;
  StateNoiseSigmas sigmas_;
};

}  // namespace caper
