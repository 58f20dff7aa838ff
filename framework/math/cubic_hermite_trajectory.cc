#include "framework/math/cubic_hermite_trajectory.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "framework/math/trajectory_checks.h"

namespace caper::math {
namespace {
constexpr const char* kCubicHermiteName = "CubicHermiteTrajectory";
}  // namespace

CubicHermiteTrajectory::CubicHermiteTrajectory(std::vector<double> breaks, Eigen::MatrixXd values,
                                               Eigen::MatrixXd derivatives)
    : breaks_(std::move(breaks), kCubicHermiteName),
      values_(std::move(values)),
      derivatives_(std::move(derivatives)) {
  internal::CheckKnotMatrix(kCubicHermiteName, "values", values_, breaks_.size());
  internal::CheckKnotMatrix(kCubicHermiteName, "derivatives", derivatives_, breaks_.size());
  if (derivatives_.rows() != values_.rows()) {
    throw std::invalid_argument(std::string(kCubicHermiteName) + ": derivatives has " +
                                std::to_string(derivatives_.rows()) + " rows but values has " +
                                std::to_string(values_.rows()));
  }
}

void CubicHermiteTrajectory::Evaluate(double t, int order, Eigen::Ref<Eigen::VectorXd> out) const {
  internal::CheckOutputSize(kCubicHermiteName, out.size(), rows());
  const bool outside = t < start_time() || t > end_time();
  if (order > 0 && outside) {
    out.setZero();
    return;
  }
  const double clamped = breaks_.Clamp(t);
  const int i = breaks_.SegmentIndex(clamped);
  const double h = breaks_.duration(i);
  const double s = (clamped - breaks_.time(i)) / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  // Weights of x_i, h v_i, x_{i+1}, h v_{i+1} in d^order x / ds^order.
  double w0 = 0.0;
  double w1 = 0.0;
  double w2 = 0.0;
  double w3 = 0.0;
  double scale = 1.0;  // (ds/dt)^order
  switch (order) {
    case 0:
      w0 = 2 * s3 - 3 * s2 + 1;
      w1 = s3 - 2 * s2 + s;
      w2 = -2 * s3 + 3 * s2;
      w3 = s3 - s2;
      break;
    case 1:
      w0 = 6 * s2 - 6 * s;
      w1 = 3 * s2 - 4 * s + 1;
      w2 = -6 * s2 + 6 * s;
      w3 = 3 * s2 - 2 * s;
      scale = 1.0 / h;
      break;
    default:
      w0 = 12 * s - 6;
      w1 = 6 * s - 4;
      w2 = -12 * s + 6;
      w3 = 6 * s - 2;
      scale = 1.0 / (h * h);
      break;
  }
  out.noalias() = (scale * w0) * values_.col(i) + (scale * w1 * h) * derivatives_.col(i) +
                  (scale * w2) * values_.col(i + 1) + (scale * w3 * h) * derivatives_.col(i + 1);
}

Eigen::VectorXd CubicHermiteTrajectory::value(double t) const {
  Eigen::VectorXd out(rows());
  Evaluate(t, 0, out);
  return out;
}

void CubicHermiteTrajectory::value(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  Evaluate(t, 0, out);
}

Eigen::VectorXd CubicHermiteTrajectory::derivative(double t) const {
  Eigen::VectorXd out(rows());
  Evaluate(t, 1, out);
  return out;
}

void CubicHermiteTrajectory::derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  Evaluate(t, 1, out);
}

Eigen::VectorXd CubicHermiteTrajectory::second_derivative(double t) const {
  Eigen::VectorXd out(rows());
  Evaluate(t, 2, out);
  return out;
}

void CubicHermiteTrajectory::second_derivative(double t, Eigen::Ref<Eigen::VectorXd> out) const {
  Evaluate(t, 2, out);
}

}  // namespace caper::math
