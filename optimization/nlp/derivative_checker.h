#pragma once

#include <Eigen/Core>

#include "optimization/nlp/constraint_set.h"
#include "optimization/nlp/cost_term.h"
#include "optimization/nlp/derivative_check_report.h"
#include "optimization/nlp/program.h"

namespace caper::opt {

/// Checks declared derivatives against central finite differences with step h·max(1, |x_j|):
/// Jacobians against differences of g, gradients against differences of f, and Hessians of
/// λᵀg (λ a fixed pseudo-random vector in [-1, 1]) or of f against differences of the block's
/// own analytic first derivatives. Works column by column with O(rows + nonzeros) memory, so it
/// scales to large blocks, at the price of 2 evaluations per column. For tests, never in a solve.
class DerivativeChecker {
 public:
  /// Throws std::invalid_argument if step is not positive.
  explicit DerivativeChecker(double step = 1e-6);

  /// Every constraint set and cost term at x (their local parts), plus the assembled program
  /// ("program": Jacobian, gradient, and Hessian of the Lagrangian if provided). Builds the
  /// program. Throws std::invalid_argument if x has the wrong size.
  DerivativeCheckReport Check(Program& program, const Eigen::VectorXd& x) const;

  DerivativeCheckEntry CheckJacobian(const ConstraintSet& set,
                                     const Eigen::VectorXd& x_local) const;
  /// Requires set.HasHessian().
  DerivativeCheckEntry CheckHessian(const ConstraintSet& set, const Eigen::VectorXd& x_local) const;
  DerivativeCheckEntry CheckGradient(const CostTerm& term, const Eigen::VectorXd& x_local) const;
  /// Requires term.HasHessian().
  DerivativeCheckEntry CheckHessian(const CostTerm& term, const Eigen::VectorXd& x_local) const;

 private:
  double step_;
};

}  // namespace caper::opt
