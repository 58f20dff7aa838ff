#pragma once

// Hand-written first derivatives of the dynamics residual's parts (dynamics_residual.h), the
// default of FullBodyDynamicsConstraint: the AutoDiff Jacobian of InverseDynamicsResidual (54
// directions through the RNEA) was ~1/3 of a full-body solve. Kept: the AutoDiff functors, as the
// reference the tests compare against.
//
// RNEA part, y = RNEA(q_k, v_k, a) [+ friction], a = (v_{k+1} − v_k)/dt:
//   ∂y/∂v_k = ∂τ/∂v − M/dt,  ∂y/∂v_{k+1} = M/dt [+ friction'],  ∂y/∂x_k = ∂τ/∂q · C,
// with ∂τ/∂q, ∂τ/∂v, M from ComputeRneaDerivativesAnalytic (Carpentier-Mansard) in the tangent
// convention M_b ← M_b Exp(ξ) (ξ = [linear; angular], base frame), and C the tangent of the knot
// coordinates [p; δ; q_j]: p (world) moves the base by ξ_lin = Rᵀ dp, and R = R_ref Exp(δ) gives
// Exp(δ + dδ) = Exp(δ) Exp(J_r(δ) dδ), so C = blockdiag(Rᵀ, J_r(δ), I).
//
// Contact part, y = J_s(q)ᵀ F, in world spatial-force form y_c = J_cᵀ f with J_c the world
// motion subspace of dof c and f = [F; p_f × F] (world origin). Moving dof j moves the foot by
// the point velocity dp_j = J_j,lin + J_j,ang × p_f, and the columns of j's subtree by J_j ×m J_c:
//   ∂y_c/∂ξ_j = J_c,ang · (dp_j × F) + [j ancestor of, or in, c's joint] (J_j ×m J_c) · f,
//   ∂y_c/∂F = dp_cᵀ,
// non-zero only on the foot's support chain (base and its leg).

#include <memory>

#include <Eigen/Core>

#include "models/multibody/rnea_derivatives.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

class AnalyticDynamicsJacobian {
 public:
  using RneaInput = Eigen::Matrix<double, InverseDynamicsResidual::kInputSize, 1>;
  using RneaJacobian = Eigen::Matrix<double, kFbVelocitySize, InverseDynamicsResidual::kInputSize>;
  using ContactJacobian =
      Eigen::Matrix<double, kFbVelocitySize, ContactGeneralizedForce::kInputSize>;
  using Residual = Eigen::Matrix<double, kFbVelocitySize, 1>;

  /// Throws std::invalid_argument unless the model's first joint is the free base (dofs 0-5) with
  /// 12 one-dof joints after it (the knot layout of knot_configuration.h).
  explicit AnalyticDynamicsJacobian(std::shared_ptr<const FullBodyKnotData> data);

  /// InverseDynamicsResidual's value y and Jacobian (18 × 54) at transcription knot `knot` and
  /// input [x_k; v_k; v_{k+1}]. Keeps q_k's placements for Contact.
  void Rnea(int knot, const RneaInput& in, Residual& y, RneaJacobian& jacobian) const;

  /// ContactGeneralizedForce's value and Jacobian (18 × 21, inputs [x_k; F]) of the foot frame
  /// `foot_frame` at the x_k of the last Rnea call.
  void Contact(int foot_frame, const Eigen::Vector3d& force, Residual& y,
               ContactJacobian& jacobian) const;

 private:
  std::shared_ptr<const FullBodyKnotData> data_;
  mutable multibody::RneaDerivativeWorkspace<double> ws_;
  mutable Eigen::VectorXd q_, v_, a_;
  mutable Eigen::MatrixXd dtau_dq_, dtau_dv_;
  mutable Eigen::Matrix3d base_rotation_t_;  // Rᵀ of the last Rnea call
  mutable Eigen::Matrix3d right_jacobian_;   // J_r(δ) of the last Rnea call
};

}  // namespace caper::opt
