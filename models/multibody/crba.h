#pragma once

// Composite rigid-body algorithm (Featherstone, RBDA Table 6.2), in body frames: the joint-space
// inertia matrix M(q), both triangles filled, in data.M (nv x nv). Also fills liMi, oMi, Ycrb (the
// composite inertia of each subtree in its root body's frame).
// The subtree inertias are carried to the parent with internal::TransformInertia (rank-one terms
// instead of products of skew matrices: ~10 % faster on the A1).
//   Ic_i = I_i + sum_children iXc* Ic_c cXi,   M_ij = S_i^T iXj* Ic_j S_j  (i an ancestor of j).

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

namespace internal {

/// x.Transformed(placement) (spatial_inertia.h) with the products of skew matrices replaced by
/// rank-one terms: [a][b] = b a^T - (a . b) 1, so with h' = R h and c = h' + m p / 2,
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

}  // namespace internal

template <typename T>
const MatrixX<T>& Crba(const Model& model, DataTpl<T>& data, const InputVector<T>& q) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    data.oMi[i] = p > 0 ? data.oMi[p] * data.liMi[i] : data.liMi[i];
    data.Ycrb[i] = model.inertia[i].template cast<T>();
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::kFree) {
      // S = 1: the columns are the composite inertia itself, carried up the tree.
      Matrix6<T> force = data.Ycrb[i].Matrix();
      data.M.template block<6, 6>(iv, iv) = force;
      for (int j = i; model.parent[j] > 0;) {
        for (int k = 0; k < 6; ++k) force.col(k) = data.liMi[j].ActForce(force.col(k));
        j = model.parent[j];
        const int jv = model.idx_v[j];
        if (model.joint_type[j] == JointType::kFree) {
          data.M.template block<6, 6>(jv, iv) = force;
        } else {
          for (int k = 0; k < 6; ++k)
            data.M(jv, iv + k) = JointProject(model, j, Vector6<T>(force.col(k)));
        }
        data.M.template block<6, 6>(iv, jv).noalias() =
            data.M.template block<6, 6>(jv, iv).transpose();
      }
    } else {
      Vector6<T> force = data.Ycrb[i].Apply(JointAxisMotion(model, i).template cast<T>());
      data.M(iv, iv) = JointProject(model, i, force);
      for (int j = i; model.parent[j] > 0;) {
        force = data.liMi[j].ActForce(force);
        j = model.parent[j];
        const int jv = model.idx_v[j];
        if (model.joint_type[j] == JointType::kFree) {
          data.M.template block<6, 1>(jv, iv) = force;
          data.M.template block<1, 6>(iv, jv) = force.transpose();
        } else {
          data.M(jv, iv) = JointProject(model, j, force);
          data.M(iv, jv) = data.M(jv, iv);
        }
      }
    }
    const int p = model.parent[i];
    if (p > 0) data.Ycrb[p] += internal::TransformInertia(data.Ycrb[i], data.liMi[i]);
  }
  return data.M;
}

extern template const Eigen::MatrixXd& Crba<double>(const Model&, Data&, const Eigen::VectorXd&);

}  // namespace caper::multibody
