#include "optimization/full_body/analytic_dynamics_jacobian.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "framework/math/so3.h"
#include "models/multibody/spatial_vector.h"

namespace caper::opt {
namespace {

const multibody::Model& CheckedModel(const std::shared_ptr<const FullBodyKnotData>& data) {
  if (!data || !data->model) throw std::invalid_argument("AnalyticDynamicsJacobian: no model");
  const multibody::Model& m = *data->model;
  bool ok = m.nv == kFbVelocitySize && m.nq == kFbKnotSize + 1 && m.njoints >= 2 &&
            m.joint_type[1] == multibody::JointType::kFree && m.idx_v[1] == 0 && m.idx_q[1] == 0;
  for (int i = 2; ok && i < m.njoints; ++i) ok = m.nv_joint[i] == 1;
  if (!ok) {
    throw std::invalid_argument(
        "AnalyticDynamicsJacobian: the model must be a free base (joint 1) with 12 one-dof joints");
  }
  return m;
}

}  // namespace

AnalyticDynamicsJacobian::AnalyticDynamicsJacobian(std::shared_ptr<const FullBodyKnotData> data)
    : data_(std::move(data)),
      ws_(CheckedModel(data_)),
      q_(Eigen::VectorXd::Zero(kFbKnotSize + 1)),
      v_(Eigen::VectorXd::Zero(kFbVelocitySize)),
      a_(Eigen::VectorXd::Zero(kFbVelocitySize)),
      dtau_dq_(Eigen::MatrixXd::Zero(kFbVelocitySize, kFbVelocitySize)),
      dtau_dv_(Eigen::MatrixXd::Zero(kFbVelocitySize, kFbVelocitySize)),
      base_rotation_t_(Eigen::Matrix3d::Identity()),
      right_jacobian_(Eigen::Matrix3d::Identity()) {}

void AnalyticDynamicsJacobian::Rnea(int knot, const RneaInput& in, Residual& y,
                                    RneaJacobian& jacobian) const {
  constexpr int n = kFbVelocitySize;
  const multibody::Model& model = *data_->model;
  const double dt = data_->dt;
  q_ = ConfigurationFromKnot<double>(data_->reference_quaternion[knot], in, 0);
  v_ = in.segment<n>(kFbKnotSize);
  a_ = (in.segment<n>(kFbKnotSize + n) - v_) / dt;
  multibody::ComputeRneaDerivativesAnalytic(model, ws_, q_, v_, a_, dtau_dq_, dtau_dv_);
  y = ws_.tau;

  const Eigen::Vector3d delta = in.segment<3>(3);
  base_rotation_t_ = math::QuaternionToRotation(Eigen::Vector4d(q_.segment<4>(3))).transpose();
  right_jacobian_ = math::RightJacobian(delta);
  // ∂/∂x_k = ∂τ/∂q · blockdiag(Rᵀ, J_r(δ), I).
  jacobian.leftCols<3>().noalias() = dtau_dq_.leftCols<3>() * base_rotation_t_;
  jacobian.middleCols<3>(3).noalias() = dtau_dq_.middleCols<3>(3) * right_jacobian_;
  jacobian.middleCols<kFbJoints>(6) = dtau_dq_.rightCols<kFbJoints>();
  jacobian.middleCols<n>(kFbKnotSize) = dtau_dv_ - ws_.M / dt;
  jacobian.rightCols<n>() = ws_.M / dt;

  if (data_->joint_damping > 0.0 || data_->joint_coulomb > 0.0) {
    for (int i = 0; i < kFbJoints; ++i) {
      const double speed = in[kFbKnotSize + n + 6 + i];
      const double t = std::tanh(speed / data_->coulomb_smoothing);
      y[6 + i] += data_->joint_damping * speed + data_->joint_coulomb * t;
      jacobian(6 + i, kFbKnotSize + n + 6 + i) +=
          data_->joint_damping + data_->joint_coulomb * (1.0 - t * t) / data_->coulomb_smoothing;
    }
  }
}

void AnalyticDynamicsJacobian::Contact(int foot_frame, const Eigen::Vector3d& force, Residual& y,
                                       ContactJacobian& jacobian) const {
  using multibody::Vector6;
  const multibody::Model& model = *data_->model;
  const multibody::Frame& frame = model.frames[foot_frame];
  const Eigen::Vector3d foot = ws_.oMi[frame.body].ActPoint(frame.placement.translation());
  Vector6<double> f;
  f << force, foot.cross(force);

  // The dof columns of the foot's support chain, root first, with their joint's depth.
  std::array<int, kFbVelocitySize> cols{};
  std::array<int, kFbVelocitySize> depth{};
  int count = 0;
  const std::vector<int>& support = model.support[frame.body];
  for (int s = 0; s < static_cast<int>(support.size()); ++s) {
    const int b = support[s];
    for (int c = 0; c < model.nv_joint[b]; ++c) {
      cols[count] = model.idx_v[b] + c;
      depth[count++] = s;
    }
  }
  std::array<Eigen::Vector3d, kFbVelocitySize> dp;  // foot point velocity per dof
  for (int i = 0; i < count; ++i) {
    const auto jc = ws_.J.col(cols[i]);
    dp[i] = jc.head<3>() + jc.tail<3>().cross(foot);
  }

  y.setZero();
  jacobian.setZero();
  Eigen::Matrix<double, kFbVelocitySize, kFbVelocitySize> dy_dxi =
      Eigen::Matrix<double, kFbVelocitySize, kFbVelocitySize>::Zero();
  for (int k = 0; k < count; ++k) {
    const int ck = cols[k];
    const Vector6<double> jk = ws_.J.col(ck);
    y[ck] = jk.dot(f);
    jacobian.block<1, 3>(ck, kFbKnotSize) = dp[k].transpose();
    for (int j = 0; j < count; ++j) {
      double d = jk.tail<3>().dot(dp[j].cross(force));
      if (depth[j] <= depth[k]) {
        d += multibody::CrossMotion(Vector6<double>(ws_.J.col(cols[j])), jk).dot(f);
      }
      dy_dxi(ck, cols[j]) = d;
    }
  }
  jacobian.leftCols<3>().noalias() = dy_dxi.leftCols<3>() * base_rotation_t_;
  jacobian.middleCols<3>(3).noalias() = dy_dxi.middleCols<3>(3) * right_jacobian_;
  jacobian.middleCols<kFbJoints>(6) = dy_dxi.rightCols<kFbJoints>();
}

}  // namespace caper::opt
