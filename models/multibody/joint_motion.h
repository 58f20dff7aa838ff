#pragma once

// Per-joint kinematics shared by the algorithms: the joint's placement for a configuration, its
// motion subspace S (body frame, linear first) and S applied to joint rates.
//   revolute/continuous about unit axis a: X_J = (Rot(a, q), 0),  S = [0; a]
//   prismatic along a:                     X_J = (1, a q),        S = [a; 0]
//   free, q = [p; x y z w]:                X_J = (R(quat), p),    S = 1 (6x6)
// liMi = joint_placement * X_J. The quaternion is assumed unit (not renormalized here).

#include <cmath>

#include "models/multibody/model.h"

namespace caper::multibody {

/// The rotation matrix of a unit quaternion given as (x, y, z, w).
template <typename T>
Matrix3<T> QuaternionToRotation(const T& x, const T& y, const T& z, const T& w) {
  Matrix3<T> r;
  const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, xw = x * w,
          yw = y * w, zw = z * w;
  r << T(1) - T(2) * (yy + zz), T(2) * (xy - zw), T(2) * (xz + yw),  //
      T(2) * (xy + zw), T(1) - T(2) * (xx + zz), T(2) * (yz - xw),   //
      T(2) * (xz - yw), T(2) * (yz + xw), T(1) - T(2) * (xx + yy);
  return r;
}

/// Rotation by angle about a unit axis (Rodrigues).
template <typename T>
Matrix3<T> AxisAngleToRotation(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T s = sin(angle), c = cos(angle), t = T(1) - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3<T> r;
  r << c + t * (x * x), t * (x * y) - s * z, t * (x * z) + s * y,  //
      t * (x * y) + s * z, c + t * (y * y), t * (y * z) - s * x,   //
      t * (x * z) - s * y, t * (y * z) + s * x, c + t * (z * z);
  return r;
}

/// The motion subspace of a 1-dof joint (body frame).
inline Vector6<double> JointAxisMotion(const Model& model, int i) {
  Vector6<double> s = Vector6<double>::Zero();
  if (model.joint_type[i] == JointType::kPrismatic) {
    s.head<3>() = model.joint_axis[i];
  } else {
    s.tail<3>() = model.joint_axis[i];
  }
  return s;
}

/// For a 1-dof joint on +x, +y or +z (Model::principal_axis), the index of the single non-zero
/// (unit) entry of S: S^T f = f[index], U = IA S = column `index` of IA. Else -1.
inline int JointAxisIndex(const Model& model, int i) {
  const int k = model.principal_axis[i];
  if (k < 0 || model.nv_joint[i] != 1) return -1;
  return model.joint_type[i] == JointType::kPrismatic ? k : 3 + k;
}

/// k (0, 1, 2) when joint i's liMi rotation is a rotation about +e_k (a revolute joint on a
/// principal axis whose placement does not rotate), else -1.
inline int JointRotationAxis(const Model& model, int i) {
  const JointType type = model.joint_type[i];
  if (type != JointType::kRevolute && type != JointType::kContinuous) return -1;
  const int k = model.principal_axis[i];
  return k >= 0 && model.joint_placement[i].rotation() == Eigen::Matrix3d::Identity() ? k : -1;
}

/// liMi for joint i at configuration q.
template <typename T>
SE3Tpl<T> JointPlacement(const Model& model, int i, const VectorX<T>& q) {
  const SE3& xtree = model.joint_placement[i];
  const int iq = model.idx_q[i];
  switch (model.joint_type[i]) {
    case JointType::kFree: {
      const SE3Tpl<T> joint(QuaternionToRotation(q[iq + 3], q[iq + 4], q[iq + 5], q[iq + 6]),
                            q.template segment<3>(iq));
      return xtree.template cast<T>() * joint;
    }
    case JointType::kPrismatic: {
      const Matrix3<T> r = xtree.rotation().template cast<T>();
      const Vector3<T> p = xtree.translation().template cast<T>() +
                           r * (model.joint_axis[i].template cast<T>() * q[iq]);
      return SE3Tpl<T>(r, p);
    }
    case JointType::kRevolute:
    case JointType::kContinuous: {
      const int k = model.principal_axis[i];
      if (k >= 0) {
        // xtree.R * Rot_k(q): mixes the two columns orthogonal to the axis.
        using std::cos;
        using std::sin;
        const T s = sin(q[iq]), c = cos(q[iq]);
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const Eigen::Matrix3d& rt = xtree.rotation();
        Matrix3<T> r;
        r.col(k) = rt.col(k).template cast<T>();
        r.col(a) = c * rt.col(a).template cast<T>() + s * rt.col(b).template cast<T>();
        r.col(b) = c * rt.col(b).template cast<T>() - s * rt.col(a).template cast<T>();
        return SE3Tpl<T>(r, xtree.translation().template cast<T>());
      }
    }
      return SE3Tpl<T>(
          xtree.rotation().template cast<T>() * AxisAngleToRotation(model.joint_axis[i], q[iq]),
          xtree.translation().template cast<T>());
    case JointType::kFixedToWorld:
      break;
  }
  return xtree.template cast<T>();
}

/// S qdot (the joint's velocity across it, body frame) for joint i; x has nv entries.
template <typename T>
Vector6<T> JointMotion(const Model& model, int i, const VectorX<T>& x) {
  const int iv = model.idx_v[i];
  if (model.joint_type[i] == JointType::kFree) return x.template segment<6>(iv);
  Vector6<T> out = Vector6<T>::Zero();
  if (model.joint_type[i] == JointType::kPrismatic) {
    out.template head<3>() = model.joint_axis[i].template cast<T>() * x[iv];
  } else {
    out.template tail<3>() = model.joint_axis[i].template cast<T>() * x[iv];
  }
  return out;
}

/// S^T f for a 1-dof joint.
template <typename T>
T JointProject(const Model& model, int i, const Vector6<T>& f) {
  if (model.joint_type[i] == JointType::kPrismatic) {
    return f.template head<3>().dot(model.joint_axis[i].template cast<T>());
  }
  return f.template tail<3>().dot(model.joint_axis[i].template cast<T>());
}

}  // namespace caper::multibody
