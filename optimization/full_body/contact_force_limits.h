#pragma once

// Linear per-knot limits: the friction cone of §II-C for a world-frame contact force on flat
// terrain (normal +z), and the actuator's voltage envelope (a1::ActuatorModel):
//   −V_max ≤ τ·R/(K_t·g_r) + q̇·g_r·K_t ≤ V_max
// at both ends of the interval τ_k acts over (q̇_k and q̇_k+1), an option shared with the plant.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "optimization/full_body/knot_configuration.h"

namespace caper::opt {

/// The friction cone |F_xy| ≤ μ F_z as the regular octagon inscribed in it, eight rows ≤ 0:
///   cos θ_i F_x + sin θ_i F_y − μ cos(π/8) F_z,   θ_i = π/8 + i π/4,
/// whose vertices lie on the cone along ±x and ±y (the full μ where a jump pushes) and whose
/// sides come within cos(π/8) = 0.924 of it in between (F_z ≥ F_min is a variable bound). The
/// paper's pyramid |F_x|, |F_y| ≤ μ F_z circumscribes the cone instead: its corners reach √2 μ,
/// the plans pushed in them, and the plant's Coulomb friction, isotropic, cannot give that
/// (benchmarks/RESULTS.md, "Robustness", the friction cone).
struct FrictionPolygon {
  static constexpr int kInputSize = 3;
  static constexpr int kOutputSize = 8;
  double mu = 0.6;

  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& f, Eigen::Matrix<T, 8, 1>& y) const {
    const double half_side = 0.39269908169872414;  // π/8
    const T limit = T(mu * std::cos(half_side)) * f.z();
    for (int i = 0; i < 8; ++i) {
      const double angle = half_side * (1 + 2 * i);
      y[i] = T(std::cos(angle)) * f.x() + T(std::sin(angle)) * f.y() - limit;
    }
  }

  /// The force `f` with its tangential part scaled into the polygon's inscribed circle
  /// (|F_xy| ≤ μ cos(π/8) F_z), F_z unchanged.
  Eigen::Vector3d Clamped(const Eigen::Vector3d& f) const {
    const double limit = mu * std::cos(0.39269908169872414) * std::max(f.z(), 0.0);
    const double tangential = f.head<2>().norm();
    Eigen::Vector3d out = f;
    if (tangential > limit) out.head<2>() *= limit / tangential;
    return out;
  }
};

struct VoltageEnvelope {
  static constexpr int kInputSize = 3 * kFbJoints;  // τ_k, q̇_j,k, q̇_j,k+1
  static constexpr int kOutputSize = 2 * kFbJoints;
  double torque_gain = 1.0;  // R/(K_t·g_r), V per N·m
  double speed_gain = 1.0;   // g_r·K_t, V·s/rad

  template <class T>
  void operator()(const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    for (int i = 0; i < kFbJoints; ++i) {
      y[i] = T(torque_gain) * x[i] + T(speed_gain) * x[kFbJoints + i];
      y[kFbJoints + i] = T(torque_gain) * x[i] + T(speed_gain) * x[2 * kFbJoints + i];
    }
  }
};

}  // namespace caper::opt
