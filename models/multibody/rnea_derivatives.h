#pragma once

// Analytic derivatives of the recursive Newton-Euler algorithm, after Carpentier & Mansard 2018,
// "Analytical derivatives of rigid body dynamics algorithms" (RSS), in world-frame quantities.
//
// Notation. Every spatial vector below is expressed in world coordinates at the world origin
// (linear first, spatial_vector.h). For a dof column k of joint i, J_k = oX_i S_k; the body
// velocity and acceleration (gravity folded in, a_0 = -g) obey
//   ov_i = ov_p + J_i qd_i,   oa_i = oa_p + J_i qdd_i + ov_i x J_i qd_i,
// the body force is f_i = oI_i oa_i + ov_i x* oI_i ov_i, the force across joint i is
// F_i = sum of f over the subtree of i, and tau_i = J_i^T F_i.
//
// Tangent directions. For dof column j of joint J (a 1-dof joint's angle, or one of the six
// body-frame directions of a free joint, the convention of Integrate/Difference: M <- M Exp(δ)),
// perturbing q by δ_j moves the whole subtree of J rigidly by the world twist J_j, except for the
// part that does not move with it. Every world quantity x of that subtree splits into
//   ∂x/∂δ_j = (J_j acting on x) + (the non-rigid part),
// with the non-rigid parts (Carpentier & Mansard's dv/dq and da/dq columns)
//   ov: dVdq_j = ov_p(J) x J_j,   oa: dAdq_j + dVdq_j x ov_i,
//   dAdq_j = oa_p x J_j + ov_p x dVdq_j,
// and oI has none. The rigid parts cancel in J_k^T F_k whenever both J_k and F_k move (k in the
// subtree of J). Summed over a subtree, the non-rigid part of ∂F is Y dAdq_j + D dVdq_j with the
// composite inertia Y = sum oI and the composite "inertia variation"
//   D = sum ( [ov x*] oI - oI [ov x] + H(oI ov) ),   H(h) x := x x* h,
// (linear in the bodies' velocities, so it sums over the subtree like Y). Hence, for row k and
// column j:
//   k in the subtree of J:      ∂tau_k/∂δ_j = J_k^T (Y_k dAdq_j + D_k dVdq_j),
//   k a strict ancestor of J:   ∂tau_k/∂δ_j = J_k^T (J_j x* F_J + Y_J dAdq_j + D_J dVdq_j),
//   otherwise 0.
// The velocity derivatives have the same structure with (dAdv_j, J_j) for (dAdq_j, dVdq_j),
//   dAdv_j = (ov_p + ov_J) x J_j,
// and no J_j x* F term (a velocity does not move the frames). The joint-space inertia comes free:
// M_kj = J_k^T Y_k J_j for J an ancestor of (or equal to) k's joint.
//
// Cost O(n d) for depth d; for double no heap allocation (workspace preallocated).

#include <vector>

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

/// Workspace of ComputeRneaDerivativesAnalytic, preallocated for one model.
template <typename T>
struct RneaDerivativeWorkspace {
  explicit RneaDerivativeWorkspace(const Model& model)
      : liMi(model.njoints),
        oMi(model.njoints),
        ov(model.njoints, Vector6<T>::Zero()),
        oa(model.njoints, Vector6<T>::Zero()),
        of(model.njoints, Vector6<T>::Zero()),
        oYcrb(model.njoints, Matrix6<T>::Zero()),
        doYcrb(model.njoints, Matrix6<T>::Zero()),
        J(Matrix6X<T>::Zero(6, model.nv)),
        dVdq(Matrix6X<T>::Zero(6, model.nv)),
        dAdq(Matrix6X<T>::Zero(6, model.nv)),
        dAdv(Matrix6X<T>::Zero(6, model.nv)),
        tau(VectorX<T>::Zero(model.nv)),
        M(MatrixX<T>::Zero(model.nv, model.nv)) {}

  std::vector<SE3Tpl<T>> liMi, oMi;
  /// Per body (world frame): velocity, acceleration with gravity, and, after the backward pass,
  /// the force across the joint F_i; composite inertia Y_i and variation D_i of the subtree.
  std::vector<Vector6<T>> ov, oa, of;
  std::vector<Matrix6<T>> oYcrb, doYcrb;
  /// Per dof column: J (world motion subspace), dVdq, dAdq, dAdv (6 x nv).
  Matrix6X<T> J, dVdq, dAdq, dAdv;
  VectorX<T> tau;  ///< RNEA(q, v, a) (by-product)
  MatrixX<T> M;    ///< M(q), both triangles (by-product)
};

namespace internal {

/// [m x] as a 6x6 matrix (motion cross product, linear first).
template <typename T>
Matrix6<T> MotionCrossMatrix(const Vector6<T>& m) {
  Matrix6<T> out;
  const Matrix3<T> sv = Skew<T>(m.template head<3>()), sw = Skew<T>(m.template tail<3>());
  out.template topLeftCorner<3, 3>() = sw;
  out.template topRightCorner<3, 3>() = sv;
  out.template bottomLeftCorner<3, 3>().setZero();
  out.template bottomRightCorner<3, 3>() = sw;
  return out;
}

/// Columns of `in` mapped by m x (motion cross product), written to `out`.
template <typename T, typename In, typename Out>
void MotionCrossColumns(const Vector6<T>& m, const In& in, Out&& out) {
  const Vector3<T> v = m.template head<3>(), w = m.template tail<3>();
  for (int c = 0; c < in.cols(); ++c) {
    const Vector3<T> lin = in.col(c).template head<3>(), ang = in.col(c).template tail<3>();
    out.col(c).template head<3>() = w.cross(lin) + v.cross(ang);
    out.col(c).template tail<3>() = w.cross(ang);
  }
}

// One joint of the forward pass, N = the joint's dof count (1 or 6).
template <int N, typename T>
void RneaDerivativeForwardJoint(const Model& model, RneaDerivativeWorkspace<T>& ws, int i,
                                const VectorX<T>& v, const VectorX<T>& a,
                                const Vector6<T>& world_acceleration) {
  const int p = model.parent[i];
  const int iv = model.idx_v[i];
  const SE3Tpl<T>& omi = ws.oMi[i];
  auto J = ws.J.template middleCols<N>(iv);
  if constexpr (N == 6) {
    J = omi.MotionMatrix();
  } else {
    J = omi.ActMotion(JointAxisMotion(model, i).template cast<T>());
  }
  const Vector6<T> ov_p = p > 0 ? ws.ov[p] : Vector6<T>::Zero();
  const Vector6<T> oa_p = p > 0 ? ws.oa[p] : world_acceleration;
  const Vector6<T> vj = J * v.template segment<N>(iv);
  ws.ov[i] = ov_p + vj;
  ws.oa[i] = oa_p + J * a.template segment<N>(iv) + CrossMotion(ws.ov[i], vj);

  auto dVdq = ws.dVdq.template middleCols<N>(iv);
  auto dAdq = ws.dAdq.template middleCols<N>(iv);
  auto dAdv = ws.dAdv.template middleCols<N>(iv);
  if (p > 0) {
    MotionCrossColumns(ov_p, J, dVdq);
  } else {
    dVdq.setZero();
  }
  MotionCrossColumns(oa_p, J, dAdq);
  if (p > 0) {
    Eigen::Matrix<T, 6, N> tmp;
    MotionCrossColumns(ov_p, dVdq, tmp);
    dAdq += tmp;
  }
  MotionCrossColumns(Vector6<T>(ov_p + ws.ov[i]), J, dAdv);

  // Body inertia in the world, its force, and its variation [ov x*] I - I [ov x] + H(I ov).
  const SpatialInertiaTpl<T> oinertia = model.inertia[i].template cast<T>().Transformed(omi);
  const Vector6<T> h = oinertia.Apply(ws.ov[i]);
  ws.of[i] = oinertia.Apply(ws.oa[i]) + CrossForce(ws.ov[i], h);
  const Matrix6<T> Y = oinertia.Matrix();
  ws.oYcrb[i] = Y;
  // [ov x*] = -[ov x]^T and Y symmetric: [ov x*] Y - Y [ov x] = -(P + P^T) with P = Y [ov x].
  const Matrix6<T> P = Y * MotionCrossMatrix(ws.ov[i]);
  Matrix6<T>& D = ws.doYcrb[i];
  D = -(P + P.transpose());
  // H(h) x = x x* h = [-[h_lin] w_x ; -[h_ang] w_x - [h_lin] v_x].
  const Matrix3<T> shl = Skew<T>(h.template head<3>()), sha = Skew<T>(h.template tail<3>());
  D.template topRightCorner<3, 3>() -= shl;
  D.template bottomLeftCorner<3, 3>() -= shl;
  D.template bottomRightCorner<3, 3>() -= sha;
}

// Rows of joint i against the columns of ancestor (or same) joint j: case "k in the subtree".
template <int N, int NJ, typename T, typename Psi>
void RneaDerivativeRowBlock(RneaDerivativeWorkspace<T>& ws, int iv, int jv, const Psi& psi1,
                            const Psi& psi2, MatrixX<T>& dtau_dq, MatrixX<T>& dtau_dv) {
  const auto J = ws.J.template middleCols<NJ>(jv);
  dtau_dq.template block<N, NJ>(iv, jv).noalias() =
      psi1.transpose() * ws.dAdq.template middleCols<NJ>(jv) +
      psi2.transpose() * ws.dVdq.template middleCols<NJ>(jv);
  dtau_dv.template block<N, NJ>(iv, jv).noalias() =
      psi1.transpose() * ws.dAdv.template middleCols<NJ>(jv) + psi2.transpose() * J;
  ws.M.template block<N, NJ>(iv, jv).noalias() = psi1.transpose() * J;
  if (jv != iv) ws.M.template block<NJ, N>(jv, iv) = ws.M.template block<N, NJ>(iv, jv).transpose();
}

// Rows of strict ancestor joint k against the columns of joint i: case "k a strict ancestor".
template <int N, int NK, typename T, typename C>
void RneaDerivativeColumnBlock(RneaDerivativeWorkspace<T>& ws, int kv, int iv, const C& cq,
                               const C& cv, MatrixX<T>& dtau_dq, MatrixX<T>& dtau_dv) {
  const auto Jk = ws.J.template middleCols<NK>(kv);
  dtau_dq.template block<NK, N>(kv, iv).noalias() = Jk.transpose() * cq;
  dtau_dv.template block<NK, N>(kv, iv).noalias() = Jk.transpose() * cv;
}

template <int N, typename T>
void RneaDerivativeBackwardJoint(const Model& model, RneaDerivativeWorkspace<T>& ws, int i,
                                 MatrixX<T>& dtau_dq, MatrixX<T>& dtau_dv) {
  const int iv = model.idx_v[i];
  const auto J = ws.J.template middleCols<N>(iv);
  const Matrix6<T>& Y = ws.oYcrb[i];
  const Matrix6<T>& D = ws.doYcrb[i];
  const Vector6<T>& F = ws.of[i];
  ws.tau.template segment<N>(iv).noalias() = J.transpose() * F;

  const Eigen::Matrix<T, 6, N> psi1 = Y * J;              // (J^T Y)^T, Y symmetric
  const Eigen::Matrix<T, 6, N> psi2 = D.transpose() * J;  // (J^T D)^T
  for (const int j : model.support[i]) {
    const int jv = model.idx_v[j];
    if (model.nv_joint[j] == 6) {
      RneaDerivativeRowBlock<N, 6>(ws, iv, jv, psi1, psi2, dtau_dq, dtau_dv);
    } else {
      RneaDerivativeRowBlock<N, 1>(ws, iv, jv, psi1, psi2, dtau_dq, dtau_dv);
    }
  }

  if (model.parent[i] > 0) {
    Eigen::Matrix<T, 6, N> cq, cv;
    for (int c = 0; c < N; ++c) cq.col(c) = CrossForce(Vector6<T>(J.col(c)), F);
    cq.noalias() += Y * ws.dAdq.template middleCols<N>(iv);
    cq.noalias() += D * ws.dVdq.template middleCols<N>(iv);
    cv.noalias() = Y * ws.dAdv.template middleCols<N>(iv);
    cv.noalias() += D * J;
    const std::vector<int>& support = model.support[i];
    for (std::size_t s = 0; s + 1 < support.size(); ++s) {
      const int k = support[s];
      const int kv = model.idx_v[k];
      if (model.nv_joint[k] == 6) {
        RneaDerivativeColumnBlock<N, 6>(ws, kv, iv, cq, cv, dtau_dq, dtau_dv);
      } else {
        RneaDerivativeColumnBlock<N, 1>(ws, kv, iv, cq, cv, dtau_dq, dtau_dv);
      }
    }
    const int p = model.parent[i];
    ws.oYcrb[p] += Y;
    ws.doYcrb[p] += D;
    ws.of[p] += F;
  }
}

}  // namespace internal

/// ∂tau/∂q (tangent space, nv columns) into dtau_dq and ∂tau/∂v into dtau_dv (both nv x nv, sized
/// by the caller) of tau = RNEA(q, v, a); also ws.tau = tau and ws.M = M(q). Joints must have 1 or
/// 6 dofs (the joint types of model.h). No heap allocation for double.
template <typename T>
void ComputeRneaDerivativesAnalytic(const Model& model, RneaDerivativeWorkspace<T>& ws,
                                    const InputVector<T>& q, const InputVector<T>& v,
                                    const InputVector<T>& a, MatrixX<T>& dtau_dq,
                                    MatrixX<T>& dtau_dv) {
  Vector6<T> world_acceleration = Vector6<T>::Zero();
  world_acceleration.template head<3>() = -model.gravity.template cast<T>();
  for (int i = 1; i < model.njoints; ++i) {
    ws.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    ws.oMi[i] = p > 0 ? ws.oMi[p] * ws.liMi[i] : ws.liMi[i];
    if (model.nv_joint[i] == 6) {
      internal::RneaDerivativeForwardJoint<6>(model, ws, i, v, a, world_acceleration);
    } else {
      internal::RneaDerivativeForwardJoint<1>(model, ws, i, v, a, world_acceleration);
    }
  }
  dtau_dq.setZero();
  dtau_dv.setZero();
  for (int i = model.njoints - 1; i > 0; --i) {
    if (model.nv_joint[i] == 6) {
      internal::RneaDerivativeBackwardJoint<6>(model, ws, i, dtau_dq, dtau_dv);
    } else {
      internal::RneaDerivativeBackwardJoint<1>(model, ws, i, dtau_dq, dtau_dv);
    }
  }
}

extern template void ComputeRneaDerivativesAnalytic<double>(
    const Model&, RneaDerivativeWorkspace<double>&, const Eigen::VectorXd&, const Eigen::VectorXd&,
    const Eigen::VectorXd&, Eigen::MatrixXd&, Eigen::MatrixXd&);

}  // namespace caper::multibody
