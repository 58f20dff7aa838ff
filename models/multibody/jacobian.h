#pragma once

// Frame Jacobians and the J̇ v term. Call after ForwardKinematics (q for the Jacobian; q, v, a for
// velocities and accelerations).
//
// Reference frames of the 6 x nv Jacobian J (rows [linear; angular]) of a frame F:
//   kLocalWorldAligned: J v = [velocity of F's origin; angular velocity], world axes.
//   kLocal:             the same expressed in F's own axes.
//   kWorld:             J v = F's spatial velocity at the world origin, world axes
//                       (linear part = velocity of the body point passing through the world
//                       origin).
// The classical acceleration of F is [d/dt of F's origin velocity; angular acceleration]; with the
// kinematics run at a = 0 it is J̇ v (kLocalWorldAligned: d/dt(J) v; kLocal: that, rotated into F).

#include "models/multibody/data.h"
#include "models/multibody/kinematics.h"

namespace caper::multibody {

enum class ReferenceFrame { kLocal, kLocalWorldAligned, kWorld };

/// J (resized to 6 x nv if needed; no allocation when it already is) of frame `frame_id`.
template <typename T>
void FrameJacobian(const Model& model, DataTpl<T>& data, int frame_id, ReferenceFrame reference,
                   Matrix6X<T>& jacobian) {
  if (jacobian.cols() != model.nv) jacobian.resize(6, model.nv);
  jacobian.setZero();
  const Frame& frame = model.frames[frame_id];
  const SE3Tpl<T>& placement = UpdateFramePlacement(model, data, frame_id);
  const Vector3<T> point =
      reference == ReferenceFrame::kWorld ? Vector3<T>::Zero() : placement.translation();
  for (const int j : model.support[frame.body]) {
    const int iv = model.idx_v[j];
    const Matrix3<T>& r = data.oMi[j].rotation();
    const Vector3<T> arm = point - data.oMi[j].translation();
    switch (model.joint_type[j]) {
      case JointType::kFree:
        jacobian.template block<3, 3>(0, iv) = r;
        jacobian.template block<3, 3>(0, iv + 3) = -Skew(arm) * r;
        jacobian.template block<3, 3>(3, iv + 3) = r;
        break;
      case JointType::kPrismatic:
        jacobian.template block<3, 1>(0, iv) = r * model.joint_axis[j].template cast<T>();
        break;
      default: {
        const Vector3<T> w = r * model.joint_axis[j].template cast<T>();
        jacobian.template block<3, 1>(0, iv) = w.cross(arm);
        jacobian.template block<3, 1>(3, iv) = w;
      }
    }
  }
  if (reference == ReferenceFrame::kLocal) {
    const Matrix3<T> rt = placement.rotation().transpose();
    for (int k = 0; k < model.nv; ++k) {
      jacobian.template block<3, 1>(0, k) = rt * jacobian.template block<3, 1>(0, k);
      jacobian.template block<3, 1>(3, k) = rt * jacobian.template block<3, 1>(3, k);
    }
  }
}

/// [origin velocity; angular velocity] of a frame, in kLocal or kLocalWorldAligned axes
/// (after ForwardKinematics with v).
template <typename T>
Vector6<T> FrameVelocity(const Model& model, const DataTpl<T>& data, int frame_id,
                         ReferenceFrame reference) {
  const Frame& frame = model.frames[frame_id];
  Vector6<T> out = frame.placement.template cast<T>().ActInvMotion(data.v[frame.body]);
  if (reference != ReferenceFrame::kLocal) {
    const Matrix3<T> r =
        data.oMi[frame.body].rotation() * frame.placement.rotation().template cast<T>();
    out.template head<3>() = r * out.template head<3>();
    out.template tail<3>() = r * out.template tail<3>();
  }
  return out;
}

/// The classical acceleration of a frame (after ForwardKinematics with v and a), in kLocal or
/// kLocalWorldAligned axes.
template <typename T>
Vector6<T> FrameClassicalAcceleration(const Model& model, const DataTpl<T>& data, int frame_id,
                                      ReferenceFrame reference) {
  const Frame& frame = model.frames[frame_id];
  const SE3Tpl<T> placement = frame.placement.template cast<T>();
  const Vector6<T> velocity = placement.ActInvMotion(data.v[frame.body]);
  Vector6<T> out = placement.ActInvMotion(data.a[frame.body]);
  out.template head<3>() += velocity.template tail<3>().cross(velocity.template head<3>());
  if (reference != ReferenceFrame::kLocal) {
    const Matrix3<T> r = data.oMi[frame.body].rotation() * placement.rotation();
    out.template head<3>() = r * out.template head<3>();
    out.template tail<3>() = r * out.template tail<3>();
  }
  return out;
}

/// J̇(q, v) v of a frame: runs ForwardKinematics(q, v, 0) and returns the classical acceleration.
template <typename T>
Vector6<T> FrameJacobianTimeDerivativeTimesV(const Model& model, DataTpl<T>& data,
                                             const InputVector<T>& q, const InputVector<T>& v,
                                             int frame_id, ReferenceFrame reference) {
  ForwardKinematics(model, data, q, v, data.zero_nv);
  return FrameClassicalAcceleration(model, data, frame_id, reference);
}

extern template void FrameJacobian<double>(const Model&, Data&, int, ReferenceFrame,
                                           Matrix6X<double>&);
extern template Vector6<double> FrameVelocity<double>(const Model&, const Data&, int,
                                                      ReferenceFrame);
extern template Vector6<double> FrameClassicalAcceleration<double>(const Model&, const Data&, int,
                                                                   ReferenceFrame);
extern template Vector6<double> FrameJacobianTimeDerivativeTimesV<double>(const Model&, Data&,
                                                                          const Eigen::VectorXd&,
                                                                          const Eigen::VectorXd&,
                                                                          int, ReferenceFrame);

}  // namespace caper::multibody
