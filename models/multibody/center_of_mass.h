#pragma once

// Centre of mass (world) and its Jacobian, and the centroidal momentum.
//
// CenterOfMass: c = sum m_i c_i / m (runs ForwardKinematics(q)); data.com, and per subtree rooted
// at body i its mass data.subtree_mass[i] and first moment data.subtree_first_moment[i] (world).
// CenterOfMassJacobian: Jcom (3 x nv) with ċ = Jcom v; column of joint j = (1/m) S_j applied to
// the subtree of j: revolute w_j x (h_j - m_j p_j), prismatic m_j a_j, free [R, -[h - m p] R] / m.

#include "models/multibody/data.h"
#include "models/multibody/kinematics.h"

namespace caper::multibody {

template <typename T>
const Vector3<T>& CenterOfMass(const Model& model, DataTpl<T>& data, const InputVector<T>& q) {
  ForwardKinematics(model, data, q);
  data.subtree_mass[0] = T(0);
  data.subtree_first_moment[0].setZero();
  for (int i = 1; i < model.njoints; ++i) {
    const T mass = T(model.inertia[i].mass());
    data.subtree_mass[i] = mass;
    data.subtree_first_moment[i] =
        mass * data.oMi[i].ActPoint(model.inertia[i].com().template cast<T>());
  }
  for (int i = model.njoints - 1; i > 0; --i) {
    const int p = model.parent[i];
    data.subtree_mass[p] += data.subtree_mass[i];
    data.subtree_first_moment[p] += data.subtree_first_moment[i];
  }
  data.com = data.subtree_first_moment[0] / data.subtree_mass[0];
  return data.com;
}

template <typename T>
const Matrix3X<T>& CenterOfMassJacobian(const Model& model, DataTpl<T>& data,
                                        const InputVector<T>& q) {
  CenterOfMass(model, data, q);
  const T inverse_mass = T(1) / data.subtree_mass[0];
  for (int j = 1; j < model.njoints; ++j) {
    const int iv = model.idx_v[j];
    const Matrix3<T>& r = data.oMi[j].rotation();
    const Vector3<T> moment =
        (data.subtree_first_moment[j] - data.subtree_mass[j] * data.oMi[j].translation()) *
        inverse_mass;
    switch (model.joint_type[j]) {
      case JointType::kFree:
        data.Jcom.template block<3, 3>(0, iv) = (data.subtree_mass[j] * inverse_mass) * r;
        data.Jcom.template block<3, 3>(0, iv + 3) = -Skew(moment) * r;
        break;
      case JointType::kPrismatic:
        data.Jcom.col(iv) =
            (data.subtree_mass[j] * inverse_mass) * (r * model.joint_axis[j].template cast<T>());
        break;
      default:
        data.Jcom.col(iv) = (r * model.joint_axis[j].template cast<T>()).cross(moment);
    }
  }
  return data.Jcom;
}

extern template const Vector3<double>& CenterOfMass<double>(const Model&, Data&,
                                                            const Eigen::VectorXd&);
extern template const Matrix3X<double>& CenterOfMassJacobian<double>(const Model&, Data&,
                                                                     const Eigen::VectorXd&);

}  // namespace caper::multibody
