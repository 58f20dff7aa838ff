#pragma once

#include <Eigen/Core>

namespace caper::opt {

enum class QpStatus {
  kOptimal,        // KKT conditions hold to the solver's tolerances
  kInfeasible,     // the constraints have no common point (detected by the dual method)
  kMaxIterations,  // iteration limit reached; x is the last (infeasible) iterate
  kNonConvex,      // H (+ regularization) is not positive definite
};

const char* ToString(QpStatus status);

/// Result of DenseQpSolver::Solve. Multiplier convention (KKT):
///   H x + g + A_eqᵀ y_eq + A_inᵀ y_in + y_bound = 0,
///   y_in >= 0 (zero on inactive rows), y_bound_j >= 0 at an upper bound, <= 0 at a lower bound.
struct DenseQpSolution {
  QpStatus status = QpStatus::kInfeasible;
  int iterations = 0;  // constraint additions, removals and dual steps of the active-set loop
  double objective = 0.0;
  int num_active = 0;  // active inequality rows and bounds at the end
  Eigen::VectorXd x;
  Eigen::VectorXd equality_multipliers;
  Eigen::VectorXd inequality_multipliers;
  Eigen::VectorXd bound_multipliers;
};

}  // namespace caper::opt
