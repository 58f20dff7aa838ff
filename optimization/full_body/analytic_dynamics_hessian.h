#pragma once

// The exact Hessian of λᵀ(dynamics residual) at one interval (the residual of
// FullBodyDynamicsConstraint: RNEA(q_k, v_k, (v_{k+1} − v_k)/dt) [+ friction] − S τ_k −
// Σ_s J_s(q_k)ᵀ F_s), for Ipopt's exact Hessian mode.
//
// Route: the analytic Jacobians of AnalyticDynamicsJacobianTpl, run once more with a forward
// AutoDiff scalar seeded on the 36 inputs the residual is nonlinear in, u = [δ_k; q_j,k; v_k;
// ω_{k+1}]; the derivative of the contracted row λᵀ∂y/∂w_c along u is row c of the Hessian. Nested
// AutoDiff over the RNEA would carry 54 × 54 second derivatives per scalar; this carries 36 first
// ones. What is left out is exactly zero:
// - p_k (the base position): the residual is invariant under a translation of the whole robot
//   (body-frame base wrench, joint torques), so p_k has no derivatives beyond the first (none).
// - pairs within [v_{k+1}; F; τ] other than those with ω_{k+1}: the acceleration of knot_step.h
//   is linear in v_{k+1} but for Exp(ω_{k+1} dt) ν_{k+1}, y = M(q) a + h(q, v_k) is linear in a,
//   the joint friction's tanh gives second derivatives on the diagonal of the joint speeds only,
//   F and τ enter linearly, and a splits into a part of v_k plus a part of v_{k+1}.
// The pairs (v_{k+1}, u) and (F, u) are rows of ∂/∂u of the contracted v_{k+1} and F columns.
// Local order of the Hessian's rows w = [u (36); v_{k+1} (18); F_0 .. F_3 (3 each)]; the rows of
// u's last three entries stay zero: ω_{k+1}'s own rows are its v_{k+1} rows.

#include <memory>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "optimization/full_body/analytic_dynamics_jacobian.h"

namespace caper::opt {

class AnalyticDynamicsHessian {
 public:
  /// u = [δ; q_j; v_k; ω_{k+1}]; the first kKnotDirections are those of knot k.
  static constexpr int kKnotDirections = 3 + kFbJoints + kFbVelocitySize;
  static constexpr int kDirections = kKnotDirections + 3;
  static constexpr int kMaxFeet = 4;
  static constexpr int kRows = kDirections + kFbVelocitySize + 3 * kMaxFeet;
  using Derivatives = Eigen::Matrix<double, kDirections, 1>;
  using Scalar = Eigen::AutoDiffScalar<Derivatives>;
  using Input = Eigen::Matrix<double, InverseDynamicsResidual::kInputSize, 1>;
  using Multipliers = Eigen::Matrix<double, kFbVelocitySize, 1>;
  /// rows()(c, d) = ∂²(λᵀy)/∂w_c ∂u_d.
  using Rows = Eigen::Matrix<double, kRows, kDirections>;

  /// Throws std::invalid_argument on a model without the knot layout (CheckedDynamicsModel).
  explicit AnalyticDynamicsHessian(std::shared_ptr<const FullBodyKnotData> data);

  /// Starts interval `knot` at input [x_k; v_k; v_{k+1}] with the residual's multipliers λ: the
  /// RNEA (and friction) part. Resets rows() and friction_diagonal().
  void Rnea(int knot, const Input& in, const Multipliers& lambda);
  /// Adds −λᵀJ_s(q_k)ᵀF of the foot frame `foot_frame` (the x_k of the last Rnea call), its
  /// force's rows at w index kDirections + kFbVelocitySize + 3·slot (slot < kMaxFeet).
  void AddContact(int slot, int foot_frame, const Eigen::Vector3d& force,
                  const Multipliers& lambda);

  const Rows& rows() const { return *rows_; }
  /// ∂²(λᵀy)/∂q̇_j,k+1² of the joint friction (12; zero without friction).
  const Eigen::Matrix<double, kFbJoints, 1>& friction_diagonal() const { return friction_; }

 private:
  using Jacobian = AnalyticDynamicsJacobianTpl<Scalar>;

  std::shared_ptr<const FullBodyKnotData> data_;
  Jacobian jacobian_;
  std::unique_ptr<Jacobian::RneaInput> in_;
  std::unique_ptr<Jacobian::Residual> y_;
  std::unique_ptr<Jacobian::RneaJacobian> rnea_;
  std::unique_ptr<Jacobian::ContactJacobian> contact_;
  std::unique_ptr<Rows> rows_;
  Eigen::Matrix<double, kFbJoints, 1> friction_;
};

}  // namespace caper::opt
