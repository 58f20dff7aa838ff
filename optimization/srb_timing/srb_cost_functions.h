#pragma once

// Per-knot terms of the SRB timing cost (2):  Σ_k ε_Ω Ω_kᵀΩ_k + ε_f f_kᵀf_k + ε_R e_Rkᵀe_Rk,
// templated on the scalar for KnotCostTerm.

#include <vector>

#include <Eigen/Core>

#include "framework/math/so3.h"

namespace caper::opt {

/// ε |x|² of a 3-vector (ε_Ω Ωᵀ Ω, or ε_f s² f̂ᵀ f̂ for a scaled force).
struct SquaredNormCost {
  static constexpr int kInputSize = 3;
  double weight = 1.0;

  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    y[0] = T(weight) * x.squaredNorm();
  }
};

/// ε |x_xy|² of a 3-vector's first two entries (ε_v |v_xy|², the touchdown's horizontal speed).
struct HorizontalSquaredNormCost {
  static constexpr int kInputSize = 3;
  double weight = 1.0;

  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    y[0] = T(weight) * (x[0] * x[0] + x[1] * x[1]);
  }
};

/// ε_f s² |f̂|² dt of a scaled force held over an interval, dt = T_i / N_i: the force term of (2) as
/// a per-second integral. Eq. (2) sums ε_f f_kᵀf_k per knot; with N_i fixed that makes a longer
/// phase free (the same number of knots, each with a smaller force), so every T_i ran to its upper
/// bound. Per second, a stance phase pays for holding the weight up (∝ T_i) against a shorter push
/// (∝ 1/T_i), which has an interior optimum. Input [f (3), T_i] (4); per-knot data 1 / N_i.
struct IntervalForceCost {
  static constexpr int kInputSize = 4;
  double weight = 1.0;
  std::vector<double> inverse_knots;

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    y[0] = T(weight * inverse_knots[knot]) * x[3] * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  }
};

/// ε_R |e_R|² with e_R = log(R_refᵀ R)^∨ (the paper's rotation error) and R_ref,k = R_0 Exp(s_k φ).
/// math::Log never assumes orthogonality (angle from atan2 of the skew and trace parts), so the
/// term stays smooth and finite on iterates that are not exactly rotations. Input R (9, column-
/// major); per-knot data R_ref,k.
struct RotationErrorCost {
  static constexpr int kInputSize = 9;
  double weight = 1.0;
  std::vector<Eigen::Matrix3d> references;

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 9, 1>& x, Eigen::Matrix<T, 1, 1>& y) const {
    Eigen::Matrix<T, 3, 3> R;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) R(r, c) = x[c * 3 + r];
    }
    const Eigen::Matrix<T, 3, 1> e = math::RotationError(references[knot], R);
    y[0] = T(weight) * e.squaredNorm();
  }
};

}  // namespace caper::opt
