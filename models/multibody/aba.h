#pragma once

// Articulated-body algorithm (Featherstone, RBDA Table 7.1), in body frames: the forward dynamics
// qdd = M(q)^-1 (tau - C(q, v) v - g(q)) in O(n), written to data.ddq (size nv).
//   pass 1: v_i, c_i = v_i x S_i qd_i, IA_i = I_i, pA_i = v_i x* I_i v_i
//   pass 2: U_i = IA_i S_i, D_i = S_i^T U_i, u_i = tau_i - S_i^T pA_i,
//           IA_p += pX*i (IA_i - U_i D_i^-1 U_i^T) iXp, pA_p += pX*i (pA_i + Ia_i c_i + U_i D_i^-1
//           u_i)
//   pass 3: a_i = iXp a_p + c_i (a_0 = -g), qdd_i = D_i^-1 (u_i - U_i^T a_i), a_i += S_i qdd_i.
// Joint damping and friction are not part of these dynamics. Also fills liMi, oMi, v, a_gf.
// An overload takes per-body external forces (fext, body frames), subtracted from pA in pass 1.

#include <vector>

#include <Eigen/Cholesky>

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

namespace internal {

// The three passes; `fext` is null (no external forces) or has model.njoints entries. With
// `q` null, pass 1 takes liMi, oMi and v from an earlier ForwardKinematics(model, data, q, v).
template <typename T>
const VectorX<T>& AbaImpl(const Model& model, DataTpl<T>& data, const VectorX<T>* q,
                          const VectorX<T>& v, const VectorX<T>& tau,
                          const std::vector<Vector6<T>>* fext) {
  for (int i = 1; i < model.njoints; ++i) {
    const int p = model.parent[i];
    const Vector6<T> vj = JointMotion(model, i, v);
    if (q != nullptr) {
      data.liMi[i] = JointPlacement(model, i, *q);
      if (p > 0) {
        data.oMi[i] = data.oMi[p] * data.liMi[i];
        data.v[i] = data.liMi[i].ActInvMotion(data.v[p]) + vj;
      } else {
        data.oMi[i] = data.liMi[i];
        data.v[i] = vj;
      }
    }
    if (p > 0) {
      data.c[i] = CrossMotion(data.v[i], vj);
    } else {
      data.c[i].setZero();
    }
    data.IA[i] = data.I_body[i];
    data.pA[i] = CrossForce(data.v[i], Vector6<T>(data.I_body[i] * data.v[i]));
    if (fext != nullptr) data.pA[i] -= (*fext)[i];
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    const int p = model.parent[i];
    if (model.joint_type[i] == JointType::kFree) {
      // Articulated inertias are symmetric positive definite: a Cholesky factor, solved against
      // one vector in pass 3, is all the free joint needs (not D^-1 as a matrix).
      data.U[i] = data.IA[i];
      data.D_llt[i].compute(data.IA[i]);
      data.u[i] = tau.template segment<6>(iv) - data.pA[i];
      if (p > 0) {
        // Ia = IA - IA IA^-1 IA = 0: only the bias is transmitted.
        const Vector6<T> pa = data.pA[i] + data.u[i];
        data.pA[p] += data.liMi[i].ActForce(pa);
      }
    } else {
      // U = IA S, D = S^T U, u = tau - S^T pA: on a principal axis S picks a column and an entry.
      const int axis = JointAxisIndex(model, i);
      Vector6<T> ucol;
      T u, d;
      if (axis >= 0) {
        ucol = data.IA[i].col(axis);
        u = tau[iv] - data.pA[i][axis];
        d = ucol[axis];
      } else {
        const Vector6<T> s = JointAxisMotion(model, i).template cast<T>();
        ucol = data.IA[i] * s;
        u = tau[iv] - s.dot(data.pA[i]);
        d = s.dot(ucol);
      }
      data.U[i].col(0) = ucol;
      const T dinv = T(1) / d;
      data.Dinv[i](0, 0) = dinv;
      data.u[i][0] = u;
      if (p > 0) {
        const Matrix6<T> ia = data.IA[i] - (ucol * dinv) * ucol.transpose();
        const Vector6<T> pa = data.pA[i] + ia * data.c[i] + ucol * (dinv * u);
        const int rotation_axis = JointRotationAxis(model, i);
        if (rotation_axis >= 0) {
          data.liMi[i].AddActInertiaMatrixAboutAxis(rotation_axis, ia, &data.IA[p]);
        } else {
          data.liMi[i].AddActInertiaMatrix(ia, &data.IA[p]);
        }
        data.pA[p] += data.liMi[i].ActForce(pa);
      }
    }
  }
  Vector6<T> world_acceleration = Vector6<T>::Zero();
  world_acceleration.template head<3>() = -model.gravity.template cast<T>();
  for (int i = 1; i < model.njoints; ++i) {
    const int iv = model.idx_v[i];
    const int p = model.parent[i];
    const Vector6<T> parent_acceleration = p > 0 ? data.a_gf[p] : world_acceleration;
    Vector6<T> acc = data.liMi[i].ActInvMotion(parent_acceleration) + data.c[i];
    if (model.joint_type[i] == JointType::kFree) {
      const Vector6<T> qdd = data.D_llt[i].solve(data.u[i] - data.U[i] * acc);  // U = IA, symmetric
      data.ddq.template segment<6>(iv) = qdd;
      acc += qdd;
    } else {
      const T qdd = data.Dinv[i](0, 0) * (data.u[i][0] - data.U[i].col(0).dot(acc));
      data.ddq[iv] = qdd;
      const int axis = JointAxisIndex(model, i);
      if (axis >= 0) {
        acc[axis] += qdd;
      } else {
        acc += JointAxisMotion(model, i).template cast<T>() * qdd;
      }
    }
    data.a_gf[i] = acc;
  }
  return data.ddq;
}

}  // namespace internal

template <typename T>
const VectorX<T>& Aba(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                      const InputVector<T>& v, const InputVector<T>& tau) {
  return internal::AbaImpl<T>(model, data, &q, v, tau, nullptr);
}

/// ABA with external forces: fext[i] (i = 1..njoints-1; entry 0, the world, is ignored) is the
/// spatial force [force; moment about body i's origin] that the environment applies to body i,
/// expressed in body i's frame. It enters pass 1 as pA_i -= fext_i, so that
///   qdd = M^-1 (tau - C v - g + sum_i J_i^T fext_i)
/// with J_i body i's Jacobian in its own frame (kLocal, at its origin). fext must have
/// model.njoints entries (not checked in the hot path). No allocation for double.
template <typename T>
const VectorX<T>& Aba(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                      const InputVector<T>& v, const InputVector<T>& tau,
                      const std::vector<Vector6<T>>& fext) {
  return internal::AbaImpl<T>(model, data, &q, v, tau, &fext);
}

/// ABA with external forces after ForwardKinematics(model, data, q, v) at the same q and v: pass 1
/// reuses the placements and velocities already in `data` instead of computing them again (the
/// plant evaluates its contacts from those kinematics first). Same result as the overload above.
template <typename T>
const VectorX<T>& AbaFromKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& v,
                                    const InputVector<T>& tau,
                                    const std::vector<Vector6<T>>& fext) {
  return internal::AbaImpl<T>(model, data, nullptr, v, tau, &fext);
}

extern template const Eigen::VectorXd& Aba<double>(const Model&, Data&, const Eigen::VectorXd&,
                                                   const Eigen::VectorXd&, const Eigen::VectorXd&);
extern template const Eigen::VectorXd& Aba<double>(const Model&, Data&, const Eigen::VectorXd&,
                                                   const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                   const std::vector<Vector6<double>>&);
extern template const Eigen::VectorXd& AbaFromKinematics<double>(
    const Model&, Data&, const Eigen::VectorXd&, const Eigen::VectorXd&,
    const std::vector<Vector6<double>>&);

}  // namespace caper::multibody
