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

namespace internal {

// Body i's velocity (and acceleration) from its parent's and joint i's rates, specialized by joint
// type: a 1-dof joint's S qd has one nonzero 3-vector, so v_i x S qd is two cross products.
template <typename T, bool kAcceleration>
void PropagateMotion(const Model& model, DataTpl<T>& data, int i, const VectorX<T>& v,
                     const VectorX<T>* a) {
  const int p = model.parent[i];
  const int iv = model.idx_v[i];
  const SE3Tpl<T>& limi = data.liMi[i];
  Vector6<T>& vi = data.v[i];
  if (model.joint_type[i] == JointType::kFree) {
    const Vector6<T> vj = v.template segment<6>(iv);
    if (p > 0) {
      vi = limi.ActInvMotion(data.v[p]) + vj;
      if constexpr (kAcceleration) {
        data.a[i] = limi.ActInvMotion(data.a[p]) + a->template segment<6>(iv) + CrossMotion(vi, vj);
      }
    } else {
      vi = vj;
      if constexpr (kAcceleration) data.a[i] = a->template segment<6>(iv);  // v x vj = 0
    }
    return;
  }
  if (p > 0) {
    vi = limi.ActInvMotion(data.v[p]);
    if constexpr (kAcceleration) data.a[i] = limi.ActInvMotion(data.a[p]);
  } else {
    vi.setZero();
    if constexpr (kAcceleration) data.a[i].setZero();
  }
  const Vector3<T> axis = model.joint_axis[i].template cast<T>();
  const Vector3<T> rate = axis * v[iv];
  if (model.joint_type[i] == JointType::kPrismatic) {
    // S qd = [rate; 0]: v x S qd = [w x rate; 0].
    vi.template head<3>() += rate;
    if constexpr (kAcceleration) {
      data.a[i].template head<3>() += axis * (*a)[iv] + vi.template tail<3>().cross(rate);
    }
  } else {
    // S qd = [0; rate]: v x S qd = [v_lin x rate; w x rate].
    vi.template tail<3>() += rate;
    if constexpr (kAcceleration) {
      data.a[i].template head<3>() += vi.template head<3>().cross(rate);
      data.a[i].template tail<3>() += axis * (*a)[iv] + vi.template tail<3>().cross(rate);
    }
  }
}

}  // namespace internal

template <typename T>
void ForwardKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                       const InputVector<T>& v) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
    } else {
      data.oMi[i] = data.liMi[i];
    }
    internal::PropagateMotion<T, false>(model, data, i, v, nullptr);
  }
}

template <typename T>
void ForwardKinematics(const Model& model, DataTpl<T>& data, const InputVector<T>& q,
                       const InputVector<T>& v, const InputVector<T>& a) {
  for (int i = 1; i < model.njoints; ++i) {
    data.liMi[i] = JointPlacement(model, i, q);
    const int p = model.parent[i];
    if (p > 0) {
      data.oMi[i] = data.oMi[p] * data.liMi[i];
    } else {
      data.oMi[i] = data.liMi[i];
    }
    internal::PropagateMotion<T, true>(model, data, i, v, &a);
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

/// The world position of one frame's origin (after ForwardKinematics): UpdateFramePlacement's
/// translation without its rotation product (what per-knot AutoDiff functors need).
template <typename T>
Vector3<T> FramePosition(const Model& model, const DataTpl<T>& data, int frame_id) {
  const Frame& frame = model.frames[frame_id];
  const Vector3<T> offset = frame.placement.translation().template cast<T>();
  return frame.body > 0 ? data.oMi[frame.body].ActPoint(offset) : offset;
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
