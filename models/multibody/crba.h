#pragma once

// Composite rigid-body algorithm (Featherstone, RBDA Table 6.2) with world-frame composites (as in
// Carpentier & Mansard 2018, sec. IV): the joint-space inertia matrix M(q), both triangles filled,
// in data.M (nv x nv). Also fills liMi, oMi and oYcrb (the composite inertia of each subtree, world
// frame, about the world origin).
//   oIc_i = oI_i + sum_children oIc_c,   M_ji = J_j^T oIc_i J_i  (j an ancestor of i, or i),
// with J_i = oX_i S_i the joint's motion subspace in the world. Transporting world-frame composites
// is a plain sum, and a 1-dof ancestor's row is one 6-vector dot product J_j . (oIc_i J_i); a free
// joint's J^T F is the force F expressed in its body frame (X^T = (X*)^-1).

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

namespace internal {

/// x.Transformed(SE3) with the products of skew matrices replaced by rank-one terms:
/// [a][b] = b a^T - (a . b) 1, so with h' = R h and c = h' + m p / 2,
///   I_o' = R I_o R^T - (p c^T + c p^T) + 2 (p . c) 1,   h'' = h' + m p.
template <typename T>
SpatialInertiaTpl<T> TransformInertia(const SpatialInertiaTpl<T>& x, const SE3Tpl<T>& placement) {
  const Matrix3<T>& r = placement.rotation();
  const Vector3<T>& p = placement.translation();
  const T m = x.mass();
  const Vector3<T> rh = r * x.first_moment();
  const Vector3<T> c = rh + (T(0.5) * m) * p;
  Matrix3<T> rot = r * x.rotational() * r.transpose();
  rot -= p * c.transpose() + c * p.transpose();
  rot.diagonal().array() += T(2) * p.dot(c);
  return SpatialInertiaTpl<T>(m, rh + m * p, rot);
}

/// J_i = oX_i S_i for a 1-dof joint (world frame at the world origin).
template <typename T>
Vector6<T> WorldJointAxis(const Model& model, int i, const SE3Tpl<T>& omi) {
  Vector6<T> out;
  const int k = model.principal_axis[i];
  const Vector3<T> axis = k >= 0
                              ? Vector3<T>(omi.rotation().col(k))
                              : Vector3<T>(omi.rotation() * model.joint_axis[i].template cast<T>());
  if (model.joint_type[i] == JointType::kPrismatic) {
    out.template head<3>() = axis;
    out.template tail<3>().setZero();
  } else {
    out.template head<3>() = omi.translation().cross(axis);
    out.template tail<3>() = axis;
  }
  return out;
}

}  // namespace internal

template <typename T>
const MatrixX<T>& Crba(const Model& model, DataTpl<T>& data, const InputVector<T>& q) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
    } else {
      data.oMi[i] = data.liMi[i];
    }
    data.oYcrb[i] = internal::TransformInertia(model.inertia[i].template cast<T>(), data.oMi[i]);
  }
  data.oYcrb[0] = SpatialInertiaTpl<T>::Zero();
  for (int i = model.njoints - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    const SpatialInertiaTpl<T>& composite = data.oYcrb[i];
    if (model.joint_type[i] == JointType::kFree) {
      // J_i = oX_i: the columns F_k = oIc_i J_i e_k; J_j^T F_k for every ancestor j and i itself.
      const Matrix6<T> x = data.oMi[i].MotionMatrix();
      for (int k = 0; k < 6; ++k) {
        const Vector6<T> force = composite.Apply(x.col(k));
        for (const int j : model.support[i]) {
          const int jv = model.idx_v[j];
          if (model.joint_type[j] == JointType::kFree) {
            data.M.template block<6, 1>(jv, iv + k) = data.oMi[j].ActInvForce(force);
          } else {
            data.M(jv, iv + k) = internal::WorldJointAxis(model, j, data.oMi[j]).dot(force);
          }
        }
      }
      for (const int j : model.support[i]) {
        if (j == i) continue;
        const int jv = model.idx_v[j];
        const int nj = model.nv_joint[j];
        data.M.block(iv, jv, 6, nj) = data.M.block(jv, iv, nj, 6).transpose();
      }
    } else {
      const Vector6<T> force = composite.Apply(internal::WorldJointAxis(model, i, data.oMi[i]));
      for (const int j : model.support[i]) {
        const int jv = model.idx_v[j];
        if (model.joint_type[j] == JointType::kFree) {
          const Vector6<T> column = data.oMi[j].ActInvForce(force);
          data.M.template block<6, 1>(jv, iv) = column;
          data.M.template block<1, 6>(iv, jv) = column.transpose();
        } else {
          data.M(jv, iv) = internal::WorldJointAxis(model, j, data.oMi[j]).dot(force);
          data.M(iv, jv) = data.M(jv, iv);
        }
      }
    }
    data.oYcrb[model.parent[i]] += composite;
  }
  return data.M;
}

extern template const Eigen::MatrixXd& Crba<double>(const Model&, Data&, const Eigen::VectorXd&);

}  // namespace caper::multibody
