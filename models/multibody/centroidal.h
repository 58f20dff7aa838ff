#pragma once

// Centroidal momentum h_g = [linear momentum; angular momentum about the CoM], world axes, and the
// centroidal momentum matrix A_g (6 x nv) with h_g = A_g v (Orin & Goswami).
// A_g's column for joint j is the world composite inertia of j's subtree applied to j's motion
// subspace (world, at the world origin), with the moment shifted from the origin to the CoM.

#include "models/multibody/center_of_mass.h"
#include "models/multibody/kinematics.h"

namespace caper::multibody {

/// h_g (data.hg); also fills data.com and the kinematics.
template <typename T>
const Vector6<T>& CentroidalMomentum(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                                     const InputVector<T>& v) {
  ForwardKinematics(model, data, q, v);
  Vector6<T> momentum = Vector6<T>::Zero();  // at the world origin
  T mass = T(0);
  Vector3<T> first_moment = Vector3<T>::Zero();
  for (int i = 1; i < model.njoints; ++i) {
    const SpatialInertiaTpl<T> inertia = model.inertia[i].template cast<T>();
    momentum += data.oMi[i].ActForce(inertia.Apply(data.v[i]));
    mass += inertia.mass();
    first_moment += data.oMi[i].rotation() * inertia.first_moment() +
                    inertia.mass() * data.oMi[i].translation();
  }
  data.com = first_moment / mass;
  data.hg = momentum;
  data.hg.template tail<3>() -= data.com.cross(momentum.template head<3>());
  return data.hg;
}

/// A_g (data.Ag); also fills data.com, data.oYcrb and the kinematics.
template <typename T>
const Matrix6X<T>& CentroidalMomentumMatrix(const Model& model, DataTpl<T>& data,
                                            const InputVector<T>& q) {
  ForwardKinematics(model, data, q);
  for (int i = 1; i < model.njoints; ++i) {
    data.oYcrb[i] = model.inertia[i].template cast<T>().Transformed(data.oMi[i]);
  }
  data.oYcrb[0] = SpatialInertiaTpl<T>::Zero();
  for (int i = model.njoints - 1; i > 0; --i) data.oYcrb[model.parent[i]] += data.oYcrb[i];
  data.com = data.oYcrb[0].first_moment() / data.oYcrb[0].mass();
  for (int j = 1; j < model.njoints; ++j) {
    const int iv = model.idx_v[j];
    auto column = [&](int k, const Vector6<T>& motion) {
      Vector6<T> force = data.oYcrb[j].Apply(motion);
      force.template tail<3>() -= data.com.cross(force.template head<3>());
      data.Ag.col(k) = force;
    };
    if (model.joint_type[j] == JointType::kFree) {
      for (int k = 0; k < 6; ++k) column(iv + k, data.oMi[j].ActMotion(Vector6<T>::Unit(k)));
    } else {
      column(iv, data.oMi[j].ActMotion(JointAxisMotion(model, j).template cast<T>()));
    }
  }
  return data.Ag;
}

extern template const Vector6<double>& CentroidalMomentum<double>(const Model&, Data&,
                                                                  const Eigen::VectorXd&,
                                                                  const Eigen::VectorXd&);
extern template const Matrix6X<double>& CentroidalMomentumMatrix<double>(const Model&, Data&,
                                                                         const Eigen::VectorXd&);

}  // namespace caper::multibody
