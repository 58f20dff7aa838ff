#pragma once

// Forward kinematics: body placements, velocities and accelerations; frame placements.
//
// After ForwardKinematics(model, data, q[, v[, a]]):
//   data.liMi[i], data.oMi[i]  placements of body i in its parent and in the world,
//   data.v[i]                  body i's spatial velocity in its own frame (with v),
//   data.a[i]                  body i's spatial acceleration in its own frame (with a; gravity not
//                              included: the derivative of v as seen in the body frame's motion).
// Recursions (Featherstone): v_i = iXp v_p + S_i qd_i, a_i = iXp a_p + S_i qdd_i + v_i x S_i qd_i.
// q, v, a have nq, nv, nv entries (sizes are the caller's responsibility: not checked in the hot
// path).

#include "models/multibody/data.h"
#include "models/multibody/joint_motion.h"

namespace caper::multibody {

template <typename T>
void ForwardKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& q) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    data.oMi[i] = p > 0 ? data.oMi[p] * data.liMi[i] : data.liMi[i];
  }
}

template <typename T>
void ForwardKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                       const InputVector<T>& v) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    const Vector6<T> vj = JointMotion(model, i, v);
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
      data.v[i] = data.liMi[i].ActInvMotion(data.v[p]) + vj;
    } else {
      data.oMi[i] = data.liMi[i];
      data.v[i] = vj;
    }
  }
}

template <typename T>
void ForwardKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                       const InputVector<T>& v, const InputVector<T>& a) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    const Vector6<T> vj = JointMotion(model, i, v);
    const Vector6<T> aj = JointMotion(model, i, a);
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
      data.v[i] = data.liMi[i].ActInvMotion(data.v[p]) + vj;
      data.a[i] = data.liMi[i].ActInvMotion(data.a[p]) + aj + CrossMotion(data.v[i], vj);
    } else {
      data.oMi[i] = data.liMi[i];
      data.v[i] = vj;
      data.a[i] = aj;  // v x vj = 0 with v = vj
    }
  }
}

/// data.oMf[k] = oMi[frame.body] * frame.placement for every frame (call after ForwardKinematics).
template <typename T>
void UpdateFramePlacements(const Model& model, DataTpl<T>& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    const Frame& frame = model.frames[k];
    data.oMf[k] = frame.body > 0 ? data.oMi[frame.body] * frame.placement.template cast<T>()
                                 : frame.placement.template cast<T>();
  }
}

/// The world placement of one frame (after ForwardKinematics), also stored in data.oMf.
template <typename T>
const SE3Tpl<T>& UpdateFramePlacement(const Model& model, DataTpl<T>& data, int frame_id) {
  const Frame& frame = model.frames[frame_id];
  data.oMf[frame_id] = frame.body > 0 ? data.oMi[frame.body] * frame.placement.template cast<T>()
                                      : frame.placement.template cast<T>();
  return data.oMf[frame_id];
}

extern template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&);
extern template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&,
                                               const Eigen::VectorXd&);
extern template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&,
                                               const Eigen::VectorXd&, const Eigen::VectorXd&);
extern template void UpdateFramePlacements<double>(const Model&, Data&);

}  // namespace caper::multibody
