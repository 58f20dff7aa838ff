#pragma once

// The spatial inertia of a rigid body about a frame's origin, in that frame's coordinates.
//
// Stored as (m, h, I_o): the mass, the first mass moment h = m c (c the centre of mass) and the
// rotational inertia about the frame's origin I_o = I_c - m [c][c]. With the linear-first ordering,
// the momentum of a body moving with motion [v; w] is
//   f = m v - h × w,   n = h × v + I_o w,
// i.e. the 6x6 matrix [[m 1, -[h]], [[h], I_o]].

#include "models/multibody/se3.h"

namespace caper::multibody {

template <typename T>
class SpatialInertiaTpl {
 public:
  SpatialInertiaTpl()
      : mass_(T(0)), first_moment_(Vector3<T>::Zero()), rotational_(Matrix3<T>::Zero()) {}
  SpatialInertiaTpl(const T& mass, const Vector3<T>& first_moment, const Matrix3<T>& rotational)
      : mass_(mass), first_moment_(first_moment), rotational_(rotational) {}

  /// From the mass, the centre of mass c and the rotational inertia about c (both in this frame).
  static SpatialInertiaTpl FromMassComInertia(const T& mass, const Vector3<T>& com,
                                              const Matrix3<T>& inertia_about_com) {
    const Matrix3<T> s = Skew(com);
    return SpatialInertiaTpl(mass, mass * com, inertia_about_com - mass * s * s);
  }
  static SpatialInertiaTpl Zero() { return SpatialInertiaTpl(); }

  const T& mass() const { return mass_; }
  const Vector3<T>& first_moment() const { return first_moment_; }
  /// Rotational inertia about the frame's origin.
  const Matrix3<T>& rotational() const { return rotational_; }
  /// The centre of mass (undefined for zero mass).
  Vector3<T> com() const { return first_moment_ / mass_; }
  /// Rotational inertia about the centre of mass.
  Matrix3<T> InertiaAboutCom() const {
    const Vector3<T> c = com();
    const Matrix3<T> s = Skew(c);
    return rotational_ + mass_ * s * s;
  }

  /// The momentum I m of a body moving with motion m.
  Vector6<T> Apply(const Vector6<T>& m) const {
    Vector6<T> f;
    const Vector3<T> v = m.template head<3>(), w = m.template tail<3>();
    f.template head<3>() = mass_ * v - first_moment_.cross(w);
    f.template tail<3>() = first_moment_.cross(v) + rotational_ * w;
    return f;
  }

  /// The kinetic energy 1/2 m^T I m.
  T KineticEnergy(const Vector6<T>& m) const { return T(0.5) * m.dot(Apply(m)); }

  SpatialInertiaTpl& operator+=(const SpatialInertiaTpl& other) {
    mass_ += other.mass_;
    first_moment_ += other.first_moment_;
    rotational_ += other.rotational_;
    return *this;
  }
  SpatialInertiaTpl operator+(const SpatialInertiaTpl& other) const {
    SpatialInertiaTpl out = *this;
    out += other;
    return out;
  }

  /// This inertia, given in B coordinates, expressed in A coordinates, with aMb = x.
  SpatialInertiaTpl Transformed(const SE3Tpl<T>& x) const {
    const Matrix3<T>& r = x.rotation();
    const Vector3<T>& p = x.translation();
    const Vector3<T> rh = r * first_moment_;
    const Matrix3<T> sp = Skew(p), srh = Skew(rh);
    // I_o' = R I_o R^T - ([Rh][p] + [p][Rh]) - m [p][p].
    const Matrix3<T> rot =
        r * rotational_ * r.transpose() - (srh * sp + sp * srh) - mass_ * sp * sp;
    return SpatialInertiaTpl(mass_, rh + mass_ * p, rot);
  }

  /// The 6x6 matrix.
  Matrix6<T> Matrix() const {
    Matrix6<T> out;
    const Matrix3<T> sh = Skew(first_moment_);
    out.template topLeftCorner<3, 3>() = mass_ * Matrix3<T>::Identity();
    out.template topRightCorner<3, 3>() = -sh;
    out.template bottomLeftCorner<3, 3>() = sh;
    out.template bottomRightCorner<3, 3>() = rotational_;
    return out;
  }

  template <typename U>
  SpatialInertiaTpl<U> cast() const {
    return SpatialInertiaTpl<U>(U(mass_), first_moment_.template cast<U>(),
                                rotational_.template cast<U>());
  }

 private:
  T mass_;
  Vector3<T> first_moment_;
  Matrix3<T> rotational_;
};

using SpatialInertia = SpatialInertiaTpl<double>;

}  // namespace caper::multibody
