#pragma once

// Derivatives of the inverse and forward dynamics with respect to q (in the tangent space: columns
// are d/dδ at δ = 0 of f(q ⊕ δ), nv of them, with ⊕ the Integrate of configuration.h) and v.
//
// ComputeRneaDerivatives / ComputeAbaDerivatives are analytic (rnea_derivatives.h, after
// Carpentier & Mansard 2018) and allocation-free. The *AutoDiff variants compute the same by
// forward-mode AutoDiff through the templated RNEA, in chunks of DerivativeData::kChunk directions
// (a fixed-size derivative vector: no heap allocation per scalar), ~40x slower; they are kept as
// an independent reference for tests. There the tangent perturbation is seeded to first order,
// which is exact for first derivatives: 1-dof joints q + δ; a free joint p + R δ_lin and
// quaternion quat ⊗ (δ_ang / 2, 1).
//
// ABA derivatives use the identity qdd = ABA(q, v, tau) <=> RNEA(q, v, qdd) = tau:
//   dqdd/dq = -M^-1 dRNEA/dq |_(a = qdd),  dqdd/dv = -M^-1 dRNEA/dv |_(a = qdd),  dqdd/dtau = M^-1,
// with M^-1 from a Cholesky factorization of M (which the analytic RNEA derivative pass yields).

#include <Eigen/Cholesky>
#include <unsupported/Eigen/AutoDiff>

#include "models/multibody/data.h"
#include "models/multibody/rnea_derivatives.h"

namespace caper::multibody {

class DerivativeData {
 public:
  static constexpr int kChunk = 12;
  using ADScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, kChunk, 1>>;

  explicit DerivativeData(const Model& model);

  Eigen::MatrixXd dtau_dq, dtau_dv;  ///< RNEA derivatives (nv x nv)
  Eigen::MatrixXd ddq_dq, ddq_dv;    ///< ABA derivatives (nv x nv)
  Eigen::MatrixXd Minv;              ///< M^-1 = dqdd/dtau (nv x nv)
  Eigen::VectorXd ddq;               ///< the ABA result at which ddq_dq/ddq_dv were taken

  // Workspaces.
  Data data;
  RneaDerivativeWorkspace<double> workspace;
  DataTpl<ADScalar> ad_data;
  VectorX<ADScalar> ad_q, ad_v, ad_a;
  Eigen::LLT<Eigen::MatrixXd> llt;
};

/// Fills dd.dtau_dq and dd.dtau_dv at (q, v, a) (analytic; also dd.workspace.tau and .M).
void ComputeRneaDerivatives(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a);

/// Fills dd.ddq (= ABA(q, v, tau)), dd.ddq_dq, dd.ddq_dv, dd.Minv; also dd.dtau_dq/dv at a = ddq
/// (analytic).
void ComputeAbaDerivatives(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, const Eigen::VectorXd& tau);

/// The same as ComputeRneaDerivatives by AutoDiff (reference for tests).
void ComputeRneaDerivativesAutoDiff(const Model& model, DerivativeData& dd,
                                    const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& a);

/// The same as ComputeAbaDerivatives with the AutoDiff RNEA derivatives and M from CRBA.
void ComputeAbaDerivativesAutoDiff(const Model& model, DerivativeData& dd, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v, const Eigen::VectorXd& tau);

}  // namespace caper::multibody
