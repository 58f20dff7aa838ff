#pragma once

#include <vector>

#include <Eigen/Core>

#include "framework/math/breakpoints.h"

namespace caper::math {

/// A vector-valued piecewise-linear trajectory through knots x_0, ..., x_n at breakpoints
/// t_0 < ... < t_n: x(t) = (1 - s) x_i + s x_{i+1}, s = (t - t_i) / (t_{i+1} - t_i).
///
/// Outside [t_0, t_n] the trajectory is clamped: x(t) = x_0 before t_0 and x_n after t_n, and
/// the derivative there is zero. At an interior breakpoint the derivative is that of the segment
/// that starts there; at t_n it is that of the last segment.
/// The overloads writing into an output never allocate; the time lookup is that of Breakpoints.
class PiecewiseLinearTrajectory {
 public:
  /// values has one column per breakpoint (rows = dimension, at least 1).
  /// Throws std::invalid_argument for bad breakpoints (see Breakpoints), for
  /// "PiecewiseLinearTrajectory: values has C columns but there are N breakpoints",
  /// "PiecewiseLinearTrajectory: values has no rows", and
  /// "PiecewiseLinearTrajectory: values has a non-finite entry".
  PiecewiseLinearTrajectory(std::vector<double> breaks, Eigen::MatrixXd values);

  int rows() const { return static_cast<int>(values_.rows()); }
  double start_time() const { return breaks_.start_time(); }
  double end_time() const { return breaks_.end_time(); }
  const Breakpoints& breakpoints() const { return breaks_; }
  const Eigen::MatrixXd& values() const { return values_; }

  Eigen::VectorXd value(double t) const;
  /// Throws std::invalid_argument if out.size() != rows().
  void value(double t, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::VectorXd derivative(double t) const;
  /// Throws std::invalid_argument if out.size() != rows().
  void derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  Breakpoints breaks_;
  Eigen::MatrixXd values_;
};

}  // namespace caper::math
