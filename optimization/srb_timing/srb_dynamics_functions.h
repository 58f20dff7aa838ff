#pragma once

// Per-interval dynamics defects of the SRB timing transcription, problem (2e)-(2f), written once as
// templates on the scalar (double or nested AutoDiff) for KnotConstraintSet.
//
// Conventions shared by every functor here:
// - R maps body to world and is stored column-major (x[c·3 + r] = R(r, c)), as in (1c).
// - The duration of interval k is dt = T_i / N_i with T_i the duration variable of its phase and
//   N_i the phase's knot count (per-knot data `inverse_knots` = 1 / N_i).
// - Forces are held constant over an interval. Forces are scaled: the variables are f / s with
//   s = `force_scale` (the robot's weight), so that they are O(1). F = Σ_s f^s and
//   A = Σ_s p_f^s × f^s are the interval's total force and its moment about the world origin, in
//   the same scaled units (see WrenchSumConstraint).

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/math/so3.h"

namespace caper::opt {

/// Translational dynamics (1a) integrated exactly for a force held over the interval:
///   p_{k+1} = p_k + dt v_k + dt²/2 a,   v_{k+1} = v_k + dt a,   a = s F / m + g.
/// Input [p_k, v_k, p_{k+1}, v_{k+1}, F, T_i] (16), output the two 3-vector defects.
struct TranslationDefect {
  static constexpr int kInputSize = 16;
  static constexpr int kOutputSize = 6;
  // For PartialHessianKnotSet: every second derivative involves T_i; p_k, p_{k+1}, v_{k+1} are
  // added linearly.
  static constexpr std::array<int, 1> kHessianInputs = {15};
  static constexpr std::array<int, 9> kLinearInputs = {0, 1, 2, 6, 7, 8, 9, 10, 11};
  std::vector<double> inverse_knots;
  double force_per_mass = 1.0;  // s / m
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 16, 1>& x, Eigen::Matrix<T, 6, 1>& y) const {
    const T dt = x[15] * T(inverse_knots[knot]);
    for (int i = 0; i < 3; ++i) {
      const T a = x[12 + i] * T(force_per_mass) + T(gravity[i]);
      y[i] = x[6 + i] - x[i] - dt * x[3 + i] - T(0.5) * dt * dt * a;
      y[3 + i] = x[9 + i] - x[3 + i] - dt * a;
    }
  }
};

/// Angular dynamics (1b) as world-frame angular momentum L = R I_b Ω about the COM, whose rate is
/// the torque about the COM: L̇ = Σ_s (p_f^s - p) × f^s = A - p × F. With the forces held and p(t)
/// the exact parabola of TranslationDefect, ∫ p dt = dt p_k + dt²/2 v_k + dt³/6 a and (F/m) × F =
/// 0, so
///   L_{k+1} = L_k + dt s A - (dt p_k + dt²/2 v_k + dt³/6 g) × s F
/// holds exactly (no discretization error: (1b) is I_b Ω̇ + Ω × I_b Ω = Rᵀ τ, i.e. L̇ = τ).
/// Input [L_k, L_{k+1}, A, F, p_k, v_k, T_i] (19), output 3.
struct MomentumDefect {
  static constexpr int kInputSize = 19;
  static constexpr int kOutputSize = 3;
  // Every second derivative involves F or T_i; L_k, L_{k+1} are added linearly.
  static constexpr std::array<int, 4> kHessianInputs = {9, 10, 11, 18};
  static constexpr std::array<int, 6> kLinearInputs = {0, 1, 2, 3, 4, 5};
  std::vector<double> inverse_knots;
  double force_scale = 1.0;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 19, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
    const T dt = x[18] * T(inverse_knots[knot]);
    const T s(force_scale);
    Eigen::Matrix<T, 3, 1> arm;
    Eigen::Matrix<T, 3, 1> force;
    for (int i = 0; i < 3; ++i) {
      arm[i] = dt * x[12 + i] + T(0.5) * dt * dt * x[15 + i] + dt * dt * dt * T(gravity[i] / 6.0);
      force[i] = s * x[9 + i];
    }
    const Eigen::Matrix<T, 3, 1> moment = arm.cross(force);
    for (int i = 0; i < 3; ++i) y[i] = x[3 + i] - x[i] - dt * s * x[6 + i] + moment[i];
  }
};

/// The momentum variable's definition at a knot: R I_b Ω - L = 0.
/// Input [R (9), Ω, L] (15), output 3.
struct MomentumDefinition {
  static constexpr int kInputSize = 15;
  static constexpr int kOutputSize = 3;
  // Bilinear in R and Ω; L is added linearly.
  static constexpr std::array<int, 3> kHessianInputs = {9, 10, 11};
  static constexpr std::array<int, 3> kLinearInputs = {12, 13, 14};
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();

  template <class T>
  void operator()(const Eigen::Matrix<T, 15, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
    Eigen::Matrix<T, 3, 1> body;  // I_b Ω
    for (int r = 0; r < 3; ++r) {
      body[r] = T(inertia(r, 0)) * x[9] + T(inertia(r, 1)) * x[10] + T(inertia(r, 2)) * x[11];
    }
    for (int r = 0; r < 3; ++r) {
      y[r] = x[r] * body[0] + x[3 + r] * body[1] + x[6 + r] * body[2] - x[12 + r];
    }
  }
};

/// The rotation increment of (2f) over an interval, an auxiliary variable θ_k (so that the
/// exponential below sees 21 inputs, not 25):
///   θ_k - dt (c_k Ω_k + c_{k+1} Ω_{k+1}) - c_× dt² (Ω_k × Ω_{k+1}) = 0.
/// The paper's (2f) is (c_k, c_{k+1}, c_×) = (1, 0, 0), first order. (½, ½, 0) is the midpoint
/// rule, second order. The default (½, ½, 1/12) is the 4th-order Magnus step for Ω linear over the
/// interval (for Ṙ = R Ω̂: R_{k+1} = R_k Exp(dt (Ω_k + Ω_{k+1})/2 + dt²/12 Ω_k × Ω_{k+1})), which
/// keeps the plan within the re-integration bounds at reduced knot counts.
/// Input [θ_k, Ω_k, Ω_{k+1}, T_i] (10), output 3.
struct RotationIncrement {
  static constexpr int kInputSize = 10;
  static constexpr int kOutputSize = 3;
  // Every second derivative involves Ω_k or T_i (dt Ω, dt² Ω_k × Ω_{k+1}); θ is linear.
  static constexpr std::array<int, 4> kHessianInputs = {3, 4, 5, 9};
  static constexpr std::array<int, 3> kLinearInputs = {0, 1, 2};
  std::vector<double> inverse_knots;
  double weight_start = 0.5;         // c_k
  double weight_end = 0.5;           // c_{k+1}
  double weight_cross = 1.0 / 12.0;  // c_×

  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 10, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
    const T dt = x[9] * T(inverse_knots[knot]);
    const Eigen::Matrix<T, 3, 1> a = x.template segment<3>(3);
    const Eigen::Matrix<T, 3, 1> b = x.template segment<3>(6);
    const Eigen::Matrix<T, 3, 1> cross = a.cross(b);
    for (int i = 0; i < 3; ++i) {
      y[i] = x[i] - dt * (T(weight_start) * a[i] + T(weight_end) * b[i]) -
             T(weight_cross) * dt * dt * cross[i];
    }
  }
};

/// (2f): R_{k+1} = R_k Exp(θ_k), with Exp the exact exponential or, with `taylor`, eq. (3)'s
/// 4th-order Taylor polynomial, which is not orthogonal (‖EᵀE - I‖₂ = θ⁶/72 (1 - θ²/8)).
/// Input [R_k (9), R_{k+1} (9), θ_k (3)] (21), output the 9 entries of the defect.
struct RotationStep {
  static constexpr int kInputSize = 21;
  static constexpr int kOutputSize = 9;
  // R_k Exp(θ) is linear in R_k for fixed θ; R_{k+1} is added linearly.
  static constexpr std::array<int, 3> kHessianInputs = {18, 19, 20};
  static constexpr std::array<int, 9> kLinearInputs = {9, 10, 11, 12, 13, 14, 15, 16, 17};
  bool taylor = false;

  template <class T>
  void operator()(const Eigen::Matrix<T, 21, 1>& x, Eigen::Matrix<T, 9, 1>& y) const {
    const Eigen::Matrix<T, 3, 1> w = x.template segment<3>(18);
    const Eigen::Matrix<T, 3, 3> E = taylor ? math::ExpTaylor4(w) : math::Exp(w);
    Eigen::Matrix<T, 3, 3> R;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) R(r, c) = x[c * 3 + r];
    }
    const Eigen::Matrix<T, 3, 3> next = R * E;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) y[c * 3 + r] = x[9 + c * 3 + r] - next(r, c);
    }
  }
};

/// (2b) for the orientation: vee(R_gᵀ R_N) = 0, three rows, linear in R_N (R_N = R_g locally).
/// Fixing all nine entries of R_N instead would repeat six conditions that the chain of (2f)
/// steps from the fixed R_0 already meets (it stays on SO(3)): a rank-deficient Jacobian, which
/// Ipopt answers with huge multipliers and regularization. Input R_N (9), output 3.
struct FinalRotation {
  static constexpr int kInputSize = 9;
  static constexpr int kOutputSize = 3;
  Eigen::Matrix3d target = Eigen::Matrix3d::Identity();

  template <class T>
  void operator()(const Eigen::Matrix<T, 9, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
    Eigen::Matrix<T, 3, 3> relative;  // R_gᵀ R_N
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        relative(r, c) = T(target(0, r)) * x[c * 3] + T(target(1, r)) * x[c * 3 + 1] +
                         T(target(2, r)) * x[c * 3 + 2];
      }
    }
    y = math::Vee(relative);
  }
};

}  // namespace caper::opt
