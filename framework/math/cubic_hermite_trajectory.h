#pragma once

#include <vector>

#include <Eigen/Core>

#include "framework/math/breakpoints.h"

namespace caper::math {

/// A vector-valued piecewise-cubic Hermite trajectory: on each segment [t_i, t_{i+1}] the cubic
/// with value x_i, x_{i+1} and time derivative v_i, v_{i+1} at its ends. With h = t_{i+1} - t_i
/// and s = (t - t_i) / h,
///   x(t) = (2s^3 - 3s^2 + 1) x_i + (s^3 - 2s^2 + s) h v_i + (-2s^3 + 3s^2) x_{i+1}
///          + (s^3 - s^2) h v_{i+1}.
/// The trajectory is C^1 and reproduces any cubic exactly when given its values and derivatives.
///
/// Outside [t_0, t_n] it is clamped: x(t) = x_0 before t_0 and x_n after t_n, and the first and
/// second derivatives there are zero. At an interior breakpoint the second derivative is that of
/// the segment that starts there; at t_n that of the last segment.
/// The overloads writing into an output never allocate; the time lookup is that of Breakpoints.
class CubicHermiteTrajectory {
 public:
  /// values and derivatives have one column per breakpoint and the same number of rows.
  /// Throws std::invalid_argument for bad breakpoints (see Breakpoints), for
  /// "CubicHermiteTrajectory: values has C columns but there are N breakpoints" (likewise for
  /// derivatives), "... values has no rows", "... values has a non-finite entry", and
  /// "CubicHermiteTrajectory: derivatives has R rows but values has S".
  CubicHermiteTrajectory(std::vector<double> breaks, Eigen::MatrixXd values,
                         Eigen::MatrixXd derivatives);

  int rows() const { return static_cast<int>(values_.rows()); }
  double start_time() const { return breaks_.start_time(); }
  double end_time() const { return breaks_.end_time(); }
  const Breakpoints& breakpoints() const { return breaks_; }
  const Eigen::MatrixXd& values() const { return values_; }
  const Eigen::MatrixXd& derivatives() const { return derivatives_; }

  Eigen::VectorXd value(double t) const;
  /// Throws std::invalid_argument if out.size() != rows() (likewise below).
  void value(double t, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::VectorXd derivative(double t) const;
  void derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::VectorXd second_derivative(double t) const;
  void second_derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  // Writes the order-th time derivative (0, 1 or 2) at t into out.
  void Evaluate(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const;

  Breakpoints breaks_;
  Eigen::MatrixXd values_;
  Eigen::MatrixXd derivatives_;
};

}  // namespace caper::math
