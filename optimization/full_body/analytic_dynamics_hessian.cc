#include "optimization/full_body/analytic_dynamics_hessian.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace caper::opt {
namespace {

constexpr int kQ = 0;                   // x_k in the 54 RNEA inputs
constexpr int kV = kFbKnotSize;         // v_k
constexpr int kNext = 2 * kFbKnotSize;  // v_{k+1}
constexpr int kU = AnalyticDynamicsHessian::kDirections;

// The w index of RNEA input c (-1 for p_k).
int RowOfInput(int c) {
  if (c < kQ + 3) return -1;
  if (c < kV) return c - 3;
  if (c < kNext) return 3 + kFbJoints + (c - kV);
  return kU + (c - kNext);
}

}  // namespace

AnalyticDynamicsHessian::AnalyticDynamicsHessian(std::shared_ptr<const FullBodyKnotData> data)
    : data_(std::move(data)),
      jacobian_(data_),
      in_(std::make_unique<Jacobian::RneaInput>()),
      y_(std::make_unique<Jacobian::Residual>()),
      rnea_(std::make_unique<Jacobian::RneaJacobian>(kFbVelocitySize,
                                                     InverseDynamicsResidual::kInputSize)),
      contact_(std::make_unique<Jacobian::ContactJacobian>(kFbVelocitySize,
                                                           ContactGeneralizedForce::kInputSize)),
      rows_(std::make_unique<Rows>(Rows::Zero())),
      friction_(Eigen::Matrix<double, kFbJoints, 1>::Zero()) {}

void AnalyticDynamicsHessian::Rnea(int knot, const Input& in, const Multipliers& lambda) {
  Jacobian::RneaInput& x = *in_;
  for (int i = 0; i < InverseDynamicsResidual::kInputSize; ++i) {
    x[i] = Scalar(in[i], Derivatives::Zero());
    int d = i < kNext ? RowOfInput(i) : -1;
    if (i >= kNext + 3 && i < kNext + 6)
      d = AnalyticDynamicsHessian::kKnotDirections + (i - kNext - 3);
    if (d >= 0) x[i].derivatives()[d] = 1.0;
  }
  jacobian_.Rnea(knot, x, *y_, *rnea_);
  Rows& rows = *rows_;
  rows.setZero();
  for (int c = 0; c < InverseDynamicsResidual::kInputSize; ++c) {
    const int w = RowOfInput(c);
    if (w < 0) continue;
    for (int r = 0; r < kFbVelocitySize; ++r) {
      if (lambda[r] != 0.0) rows.row(w) += lambda[r] * (*rnea_)(r, c).derivatives().transpose();
    }
  }
  friction_.setZero();
  if (data_->joint_coulomb > 0.0) {
    const double eps = data_->coulomb_smoothing;
    for (int i = 0; i < kFbJoints; ++i) {
      const double t = std::tanh(in[kNext + 6 + i] / eps);
      friction_[i] =
          lambda[6 + i] * data_->joint_coulomb * (-2.0 * t * (1.0 - t * t)) / (eps * eps);
    }
  }
}

void AnalyticDynamicsHessian::AddContact(int slot, int foot_frame, const Eigen::Vector3d& force,
                                         const Multipliers& lambda) {
  if (slot < 0 || slot >= kMaxFeet) {
    throw std::invalid_argument("AnalyticDynamicsHessian: at most 4 stance feet");
  }
  const Jacobian::Vector3 f(Scalar(force.x(), Derivatives::Zero()),
                            Scalar(force.y(), Derivatives::Zero()),
                            Scalar(force.z(), Derivatives::Zero()));
  jacobian_.Contact(foot_frame, f, *y_, *contact_);
  Rows& rows = *rows_;
  const int force_row = kU + kFbVelocitySize + 3 * slot;
  for (int c = 3; c < ContactGeneralizedForce::kInputSize; ++c) {
    const int w = c < kFbKnotSize ? c - 3 : force_row + (c - kFbKnotSize);
    for (int r = 0; r < kFbVelocitySize; ++r) {
      if (lambda[r] != 0.0) rows.row(w) -= lambda[r] * (*contact_)(r, c).derivatives().transpose();
    }
  }
}

}  // namespace caper::opt
