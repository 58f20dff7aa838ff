#pragma once

#include <Eigen/Core>

namespace caper::opt {

/// A dense convex quadratic program
///
///   min_x  ½ xᵀ H x + gᵀ x
///   s.t.   A_eq x  = b_eq       (equality_matrix, equality_rhs;   may have 0 rows)
///          A_in x <= b_in       (inequality_matrix, inequality_rhs; may have 0 rows)
///          lower <= x <= upper  (empty vectors: no bounds; entries may be ±infinity)
///
/// Two-sided rows l <= a x <= u are written as two rows (a x <= u, -a x <= -l). Only the lower
/// triangle of H is read (H is taken symmetric).
struct DenseQp {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd equality_matrix;
  Eigen::VectorXd equality_rhs;
  Eigen::MatrixXd inequality_matrix;
  Eigen::VectorXd inequality_rhs;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;

  /// Sizes everything for n variables, num_eq equalities and num_in inequalities: zero H, g and
  /// rows, bounds ±infinity.
  void Resize(int n, int num_eq, int num_in);
  int num_variables() const { return static_cast<int>(gradient.size()); }
  int num_equalities() const { return static_cast<int>(equality_rhs.size()); }
  int num_inequalities() const { return static_cast<int>(inequality_rhs.size()); }
};

}  // namespace caper::opt
