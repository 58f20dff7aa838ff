#pragma once

// Per-knot contact and kinematic constraints of the SRB timing transcription (problem (2c), (2d)),
// templated on the scalar for KnotConstraintSet. R maps body to world, column-major.

#include <vector>

#include <Eigen/Core>

namespace caper::opt {

/// (2c) for a stance foot at a knot: the foot, seen from the COM in the body frame, stays inside
/// its workspace sphere,  |Rᵀ(p_f - p) - c̄|² - r² <= 0.  The paper prints R(p_f - p); with R
/// mapping body to world (1c) the body-frame offset is Rᵀ(p_f - p), which is what is meant.
/// Input [R (9), p (3), p_f (3)] (15), output 1; per-knot data: centre c̄ and radius r.
struct FootSphere {
  static constexpr int kInputSize = 15;
  static constexpr int kOutputSize = 1;
  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii;

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 15, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    Eigen::Matrix<T, 3, 1> d;
    for (int i = 0; i < 3; ++i) d[i] = x[12 + i] - x[9 + i];
    T sum(0.0);
    for (int c = 0; c < 3; ++c) {
      // (Rᵀ d)_c is column c of R dotted with d.
      const T body = x[c * 3] * d[0] + x[c * 3 + 1] * d[1] + x[c * 3 + 2] * d[2];
      const T e = body - T(centers[knot][c]);
      sum += e * e;
    }
    y[0] = sum - T(radii[knot] * radii[knot]);
  }
};

/// Friction cone (2d) of a stance foot on a horizontal surface: μ² f_z² - f_x² - f_y² >= 0 (with
/// f_z >= f_min > 0 as a variable bound this is the second-order cone). Input f (3), output 1.
struct FrictionCone {
  static constexpr int kInputSize = 3;
  static constexpr int kOutputSize = 1;
  double friction = 0.6;

  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& f, Eigen::Matrix<T, 1, 1>& y) const {
    y[0] = T(friction * friction) * f[2] * f[2] - f[0] * f[0] - f[1] * f[1];
  }
};

/// Clearance of a swing foot (2d). A swing foot exerts no force, so the SRB only needs some foot
/// position inside its sphere (2c) above the terrain: the sphere's top must clear it,
///   p_z + (R c̄)_z + r - h >= 0,   h = terrain height + foot radius + clearance.
/// Input [R(2,0), R(2,1), R(2,2), p_z] (4), output 1; per-knot data: c̄, r, h.
struct SwingClearance {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 1;
  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii;
  std::vector<double> heights;

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    const Eigen::Vector3d& c = centers[knot];
    y[0] = x[3] + x[0] * T(c[0]) + x[1] * T(c[1]) + x[2] * T(c[2]) + T(radii[knot] - heights[knot]);
  }
};

}  // namespace caper::opt
