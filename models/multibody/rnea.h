#pragma once

// Recursive Newton-Euler inverse dynamics (Featherstone, RBDA Table 5.1), in body frames:
//   a_0 = -g (gravity as a fictitious acceleration of the world),
//   v_i = iXp v_p + S_i qd_i,  a_i = iXp a_p + S_i qdd_i + v_i x S_i qd_i,
//   f_i = I_i a_i + v_i x* I_i v_i,  tau_i = S_i^T f_i,  f_p += pX*i f_i.
// Joint damping and friction are not part of these dynamics.
// Each function returns a reference to data.tau (size nv); also fills oMi, liMi, v, a_gf, f.

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

/// tau = M(q) a + C(q, v) v + g(q).
template <typename T>
const VectorX<T>& Rnea(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                       const InputVector<T>& v, const InputVector<T>& a) {
  Vector6<T> world_acceleration = Vector6<T>::Zero();
  world_acceleration.template head<3>() = -model.gravity.template cast<T>();
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    const Vector6<T> vj = JointMotion(model, i, v);
    const Vector6<T> aj = JointMotion(model, i, a);
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
      data.v[i] = data.liMi[i].ActInvMotion(data.v[p]) + vj;
      data.a_gf[i] = data.liMi[i].ActInvMotion(data.a_gf[p]) + aj + CrossMotion(data.v[i], vj);
    } else {
      data.oMi[i] = data.liMi[i];
      data.v[i] = vj;
      data.a_gf[i] = data.liMi[i].ActInvMotion(world_acceleration) + aj;
    }
    const SpatialInertiaTpl<T> inertia = model.inertia[i].template cast<T>();
    data.f[i] = inertia.Apply(data.a_gf[i]) + CrossForce(data.v[i], inertia.Apply(data.v[i]));
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::kFree) {
      data.tau.template segment<6>(iv) = data.f[i];
    } else {
      data.tau[iv] = JointProject(model, i, data.f[i]);
    }
    const int p = model.parent[i];
    if (p > 0) data.f[p] += data.liMi[i].ActForce(data.f[i]);
  }
  return data.tau;
}

/// g(q) (RNEA with v = 0, a = 0).
template <typename T>
const VectorX<T>& ComputeGeneralizedGravity(const Model& model, DataTpl<T>& data,
                                            const InputVector<T>& q) {
  Vector6<T> world_acceleration = Vector6<T>::Zero();
  world_acceleration.template head<3>() = -model.gravity.template cast<T>();
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
      data.a_gf[i] = data.liMi[i].ActInvMotion(data.a_gf[p]);
    } else {
      data.oMi[i] = data.liMi[i];
      data.a_gf[i] = data.liMi[i].ActInvMotion(world_acceleration);
    }
    data.v[i].setZero();
    data.f[i] = model.inertia[i].template cast<T>().Apply(data.a_gf[i]);
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::kFree) {
      data.tau.template segment<6>(iv) = data.f[i];
    } else {
      data.tau[iv] = JointProject(model, i, data.f[i]);
    }
    const int p = model.parent[i];
    if (p > 0) data.f[p] += data.liMi[i].ActForce(data.f[i]);
  }
  return data.tau;
}

/// The bias C(q, v) v + g(q) (RNEA with a = 0).
template <typename T>
const VectorX<T>& NonLinearEffects(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                                   const InputVector<T>& v) {
  return Rnea(model, data, q, v, data.zero_nv);
}

extern template const Eigen::VectorXd& Rnea<double>(const Model&, Data&, const Eigen::VectorXd&,
                                                    const Eigen::VectorXd&, const Eigen::VectorXd&);
extern template const Eigen::VectorXd& ComputeGeneralizedGravity<double>(const Model&, Data&,
                                                                         const Eigen::VectorXd&);
extern template const Eigen::VectorXd& NonLinearEffects<double>(const Model&, Data&,
                                                                const Eigen::VectorXd&,
                                                                const Eigen::VectorXd&);

}  // namespace caper::multibody
