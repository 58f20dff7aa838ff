#include "framework/math/piecewise_linear_trajectory.h"

#include <utility>

#include "framework/math/trajectory_checks.h"

namespace caper::math {
namespace {
constexpr const char* kPiecewiseLinearName = "PiecewiseLinearTrajectory";
}  // namespace

PiecewiseLinearTrajectory::PiecewiseLinearTrajectory(std::vector<double> breaks,
                                                     Eigen::MatrixXd values)
    : breaks_(std::move(breaks), kPiecewiseLinearName), values_(std::move(values)) {
  internal::CheckKnotMatrix(kPiecewiseLinearName, "values", values_, breaks_.size());
}

Eigen::VectorXd PiecewiseLinearTrajectory::value(double t) const {
  Eigen::VectorXd out(rows());
  value(t, out);
  return out;
}

void PiecewiseLinearTrajectory::value(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  internal::CheckOutputSize(kPiecewiseLinearName, out.size(), rows());
  const double clamped = breaks_.Clamp(t);
  const int i = breaks_.SegmentIndex(clamped);
  const double s = (clamped - breaks_.time(i)) / breaks_.duration(i);
  out.noalias() = (1.0 - s) * values_.col(i) + s * values_.col(i + 1);
}

Eigen::VectorXd PiecewiseLinearTrajectory::derivative(double t) const {
  Eigen::VectorXd out(rows());
  derivative(t, out);
  return out;
}

void PiecewiseLinearTrajectory::derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  internal::CheckOutputSize(kPiecewiseLinearName, out.size(), rows());
  if (t < start_time() || t > end_time()) {
    out.setZero();
    return;
  }
  const int i = breaks_.SegmentIndex(t);
  out.noalias() = (values_.col(i + 1) - values_.col(i)) / breaks_.duration(i);
}

}  // namespace caper::math
