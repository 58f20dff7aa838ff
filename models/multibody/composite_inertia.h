#pragma once

// The composite rigid-body inertia of the whole robot at a configuration: what a single-rigid-body
// (SRB) model of it should use (models/srb, eqs. (1a)-(1c) of the paper).
//
// The subtree composite inertias are accumulated leaf to root exactly as in the CRBA (Featherstone,
// RBDA sec. 6.2): Ic_i = I_i + sum over children c of iXc* Ic_c cXi
// (SpatialInertiaTpl::Transformed), into data.Ycrb (body frames), continued one step further into
// the world (data.Ycrb[0], world frame, every body of the model). That spatial inertia (m, h, I_o)
// is then expressed in the base frame B, and split into the mass m, the centre of mass c = h / m
// and the rotational inertia about the centre of mass I_c = I_o + m [c][c] (the parallel-axis
// theorem).
//
// Base frame: body 1's frame (the floating base, e.g. the A1's trunk) for a floating-base model;
// the world frame for a fixed-base one. The result depends on the joint coordinates only (for a
// floating base not on the base's own pose). Runs ForwardKinematics(q); no heap allocation.

#include "models/multibody/data.h"
#include "models/multibody/kinematics.h"

namespace caper::multibody {

template <typename T>
struct CompositeInertiaTpl {
  T mass = T(0);
  Vector3<T> com = Vector3<T>::Zero();                ///< centre of mass, base frame
  Matrix3<T> inertia_about_com = Matrix3<T>::Zero();  ///< about the COM, base axes
  SpatialInertiaTpl<T> spatial;                       ///< the same about the base frame's origin
};

using CompositeInertia = CompositeInertiaTpl<double>;

template <typename T>
CompositeInertiaTpl<T> CompositeRigidBodyInertia(const Model& model, DataTpl<T>& data,
                                                 const InputVector<T>& q) {
  ForwardKinematics(model, data, q);
  // The world's own inertia (a fixed base's merged root links) is excluded, as in TotalMass.
  data.Ycrb[0] = SpatialInertiaTpl<T>::Zero();
  for (int i = 1; i < model.njoints; ++i) data.Ycrb[i] = model.inertia[i].template cast<T>();
  for (int i = model.njoints - 1; i > 0; --i) {
    data.Ycrb[model.parent[i]] += data.Ycrb[i].Transformed(data.liMi[i]);
  }
  CompositeInertiaTpl<T> out;
  out.spatial = model.floating_base && model.njoints > 1
                    ? data.Ycrb[0].Transformed(data.oMi[1].Inverse())
                    : data.Ycrb[0];
  out.mass = out.spatial.mass();
  out.com = out.spatial.com();
  out.inertia_about_com = out.spatial.InertiaAboutCom();
  return out;
}

extern template CompositeInertiaTpl<double> CompositeRigidBodyInertia<double>(
    const Model&, Data&, const Eigen::VectorXd&);

}  // namespace caper::multibody
