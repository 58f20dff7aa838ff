#pragma once

// Linear per-knot limits: the friction pyramid of §II-C for a world-frame contact force on flat
// terrain (normal +z), |F_x| ≤ μ F_z and |F_y| ≤ μ F_z as four rows ≤ 0 (F_z ≥ F_min is a
// variable bound), and the actuator's voltage envelope (a1::ActuatorModel):
//   −V_max ≤ τ·R/(K_t·g_r) + q̇·g_r·K_t ≤ V_max
// at both ends of the interval τ_k acts over (q̇_k and q̇_k+1), an option shared with the plant.

#include <Eigen/Core>

#include "optimization/full_body/knot_configuration.h"

namespace caper::opt {

struct FrictionPyramid {
  static constexpr int kInputSize = 3;
  static constexpr int kOutputSize = 4;
  double mu = 0.6;

  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& f, Eigen::Matrix<T, 4, 1>& y) const {
    const T limit = T(mu) * f.z();
    y << f.x() - limit, -f.x() - limit, f.y() - limit, -f.y() - limit;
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
