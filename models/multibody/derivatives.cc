#include "models/multibody/derivatives.h"

#include <algorithm>

#include "models/multibody/aba.h"
#include "models/multibody/crba.h"
#include "models/multibody/rnea.h"

namespace caper::multibody {
namespace {

using ADScalar = DerivativeData::ADScalar;
using Derivative = Eigen::Matrix<double, DerivativeData::kChunk, 1>;

// Seeds direction `direction` (global index) into x if it falls in the chunk starting at `first`.
void Seed(ADScalar& x, int direction, int first, double weight = 1.0) {
  const int k = direction - first;
  if (k >= 0 && k < DerivativeData::kChunk) x.derivatives()[k] += weight;
}

// ad_q = q ⊕ δ to first order and ad_v = v + δ_v, with the directions of the chunk starting at
// `first` seeded (q directions 0..nv-1, v directions nv..2nv-1).
void SeedInputs(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                const Eigen::VectorXd& v, int first) {
  for (int i = 0; i < model.nq; ++i) dd.ad_q[i] = ADScalar(q[i], Derivative::Zero());
  for (int i = 0; i < model.nv; ++i) {
    dd.ad_v[i] = ADScalar(v[i], Derivative::Zero());
    Seed(dd.ad_v[i], model.nv + i, first);
  }
  for (int j = 1; j < model.njoints; ++j) {
    const int iq = model.idx_q[j], iv = model.idx_v[j];
    if (model.joint_type[j] != JointType::kFree) {
      Seed(dd.ad_q[iq], iv, first);
      continue;
    }
    const double x = q[iq + 3], y = q[iq + 4], z = q[iq + 5], w = q[iq + 6];
    const Eigen::Matrix3d r = QuaternionToRotation(x, y, z, w);
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) Seed(dd.ad_q[iq + k], iv + l, first, r(k, l));
    }
    // d/dδ_m of quat ⊗ (δ/2, 1) = quat ⊗ (e_m / 2, 0): vector part (w e_m + u × e_m)/2, scalar
    // part -u_m/2, with u = (x, y, z).
    const Eigen::Vector3d u(x, y, z);
    for (int m = 0; m < 3; ++m) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(m);
      const Eigen::Vector3d dv = 0.5 * (w * e + u.cross(e));
      for (int k = 0; k < 3; ++k) Seed(dd.ad_q[iq + 3 + k], iv + 3 + m, first, dv[k]);
      Seed(dd.ad_q[iq + 6], iv + 3 + m, first, -0.5 * u[m]);
    }
  }
}

}  // namespace

DerivativeData::DerivativeData(const Model& model)
    : dtau_dq(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      dtau_dv(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      ddq_dq(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      ddq_dv(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      Minv(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      ddq(Eigen::VectorXd::Zero(model.nv)),
      data(model),
      workspace(model),
      ad_data(model),
      ad_q(model.nq),
      ad_v(model.nv),
      ad_a(model.nv),
      llt(model.nv) {}

void ComputeRneaDerivatives(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  ComputeRneaDerivativesAnalytic(model, dd.workspace, q, v, a, dd.dtau_dq, dd.dtau_dv);
}

void ComputeAbaDerivatives(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  dd.ddq = Aba(model, dd.data, q, v, tau);
  ComputeRneaDerivativesAnalytic(model, dd.workspace, q, v, dd.ddq, dd.dtau_dq, dd.dtau_dv);
  dd.llt.compute(dd.workspace.M);
  dd.Minv.setIdentity();
  dd.llt.solveInPlace(dd.Minv);
  dd.ddq_dq.noalias() = -dd.Minv * dd.dtau_dq;
  dd.ddq_dv.noalias() = -dd.Minv * dd.dtau_dv;
}

void ComputeRneaDerivativesAutoDiff(const Model& model, DerivativeData& dd,
                                    const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& a) {
  const int nv = model.nv;
  for (int i = 0; i < nv; ++i) dd.ad_a[i] = ADScalar(a[i], Derivative::Zero());
  for (int first = 0; first < 2 * nv; first += DerivativeData::kChunk) {
    SeedInputs(model, dd, q, v, first);
    const VectorX<ADScalar>& tau = Rnea(model, dd.ad_data, dd.ad_q, dd.ad_v, dd.ad_a);
    const int count = std::min(DerivativeData::kChunk, 2 * nv - first);
    for (int k = 0; k < count; ++k) {
      const int direction = first + k;
      Eigen::MatrixXd& target = direction < nv ? dd.dtau_dq : dd.dtau_dv;
      const int column = direction < nv ? direction : direction - nv;
      for (int r = 0; r < nv; ++r) target(r, column) = tau[r].derivatives()[k];
    }
  }
}

void ComputeAbaDerivativesAutoDiff(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  dd.ddq = Aba(model, dd.data, q, v, tau);
  ComputeRneaDerivativesAutoDiff(model, dd, q, v, dd.ddq);
  dd.llt.compute(Crba(model, dd.data, q));
  dd.Minv.setIdentity();
  dd.llt.solveInPlace(dd.Minv);
  dd.ddq_dq.noalias() = -dd.Minv * dd.dtau_dq;
  dd.ddq_dv.noalias() = -dd.Minv * dd.dtau_dv;
}

}  // namespace caper::multibody
