#pragma once

// A rigid transform (element of SE(3)) and its action on points and spatial vectors.
//
// SE3Tpl{R, p} is the placement of a frame B in a frame A ("aMb"): a point with coordinates x_b in
// B has coordinates x_a = R x_b + p in A. Motion and force vectors use the linear-first ordering of
// spatial_vector.h.

#include "models/multibody/spatial_vector.h"

namespace caper::multibody {

template <typename T>
class SE3Tpl {
 public:
  SE3Tpl() : rotation_(Matrix3<T>::Identity()), translation_(Vector3<T>::Zero()) {}
  SE3Tpl(const Matrix3<T>& rotation, const Vector3<T>& translation)
      : rotation_(rotation), translation_(translation) {}

  static SE3Tpl Identity() { return SE3Tpl(); }

  const Matrix3<T>& rotation() const { return rotation_; }
  const Vector3<T>& translation() const { return translation_; }
  Matrix3<T>& rotation() { return rotation_; }
  Vector3<T>& translation() { return translation_; }

  /// aMb * bMc = aMc.
  SE3Tpl operator*(const SE3Tpl& other) const {
    return SE3Tpl(rotation_ * other.rotation_, rotation_ * other.translation_ + translation_);
  }
  /// bMa.
  SE3Tpl Inverse() const {
    const Matrix3<T> rt = rotation_.transpose();
    return SE3Tpl(rt, -(rt * translation_));
  }
  /// aMb^-1 * aMc = bMc without forming the inverse.
  SE3Tpl InverseTimes(const SE3Tpl& other) const {
    const Matrix3<T> rt = rotation_.transpose();
    return SE3Tpl(rt * other.rotation_, rt * (other.translation_ - translation_));
  }

  /// A point from B to A coordinates.
  Vector3<T> ActPoint(const Vector3<T>& x) const { return rotation_ * x + translation_; }

  /// A motion vector from B to A coordinates: w_a = R w_b, v_a = R v_b + p × w_a.
  Vector6<T> ActMotion(const Vector6<T>& m) const {
    Vector6<T> out;
    out.template tail<3>() = rotation_ * m.template tail<3>();
    out.template head<3>() =
        rotation_ * m.template head<3>() + translation_.cross(out.template tail<3>());
    return out;
  }
  /// A motion vector from A to B coordinates.
  Vector6<T> ActInvMotion(const Vector6<T>& m) const {
    Vector6<T> out;
    out.template tail<3>() = rotation_.transpose() * m.template tail<3>();
    out.template head<3>() =
        rotation_.transpose() * (m.template head<3>() - translation_.cross(m.template tail<3>()));
    return out;
  }
  /// A force vector from B to A coordinates: f_a = R f_b, n_a = R n_b + p × f_a.
  Vector6<T> ActForce(const Vector6<T>& f) const {
    Vector6<T> out;
    out.template head<3>() = rotation_ * f.template head<3>();
    out.template tail<3>() =
        rotation_ * f.template tail<3>() + translation_.cross(out.template head<3>());
    return out;
  }
  /// A force vector from A to B coordinates.
  Vector6<T> ActInvForce(const Vector6<T>& f) const {
    Vector6<T> out;
    out.template head<3>() = rotation_.transpose() * f.template head<3>();
    out.template tail<3>() =
        rotation_.transpose() * (f.template tail<3>() - translation_.cross(f.template head<3>()));
    return out;
  }

  /// The 6x6 matrix of ActMotion.
  Matrix6<T> MotionMatrix() const {
    Matrix6<T> x;
    x.template topLeftCorner<3, 3>() = rotation_;
    x.template topRightCorner<3, 3>() = Skew(translation_) * rotation_;
    x.template bottomLeftCorner<3, 3>().setZero();
    x.template bottomRightCorner<3, 3>() = rotation_;
    return x;
  }

  /// The transform of a symmetric 6x6 force-from-motion operator (an articulated inertia) given in
  /// B coordinates into A coordinates: X* M X^-1 with X* the force action.
  Matrix6<T> ActInertiaMatrix(const Matrix6<T>& m) const {
    // Rotate the 3x3 blocks, then shift by p: with P = [p], T = [[I, 0], [P, I]], result T M' T^T.
    const Matrix3<T>& r = rotation_;
    const Matrix3<T> a = r * m.template topLeftCorner<3, 3>() * r.transpose();
    const Matrix3<T> b = r * m.template topRightCorner<3, 3>() * r.transpose();
    const Matrix3<T> c = r * m.template bottomRightCorner<3, 3>() * r.transpose();
    const Matrix3<T> pa = Skew(translation_) * a;  // P A
    const Matrix3<T> pb = Skew(translation_) * b;  // P B
    Matrix6<T> out;
    out.template topLeftCorner<3, 3>() = a;
    const Matrix3<T> top_right = b + pa.transpose();  // B + A P^T = B + (P A)^T (A symmetric)
    out.template topRightCorner<3, 3>() = top_right;
    out.template bottomLeftCorner<3, 3>() = top_right.transpose();
    // C + P B + B^T P^T + P A P^T = C + PB + (PB)^T - P A P.
    const Matrix3<T> pap = -(pa * Skew(translation_));
    out.template bottomRightCorner<3, 3>() = c + pb + pb.transpose() + pap;
    return out;
  }

  /// *out += ActInertiaMatrix(m) for a symmetric m (an inertia), without the temporaries: the
  /// three rotated blocks, then the shift by p as cross products with p instead of products with
  /// the skew matrix.
  void AddActInertiaMatrix(const Matrix6<T>& m, Matrix6<T>* out) const {
    const Matrix3<T>& r = rotation_;
    AddShiftedInertiaMatrix(Matrix3<T>(r * m.template topLeftCorner<3, 3>() * r.transpose()),
                            Matrix3<T>(r * m.template topRightCorner<3, 3>() * r.transpose()),
                            Matrix3<T>(r * m.template bottomRightCorner<3, 3>() * r.transpose()),
                            out);
  }

  /// AddActInertiaMatrix for a rotation about the principal axis k (0, 1, 2: x, y, z; the
  /// caller's precondition, e.g. a revolute joint on +x, +y or +z with no rotation in its
  /// placement): R = Rot_k(θ) only mixes the two coordinates orthogonal to k, so R M Rᵀ is
  /// plane rotations of two rows and two columns of each block instead of two 3x3 products
  /// (benchmarks/RESULTS.md, "The plant and closed-loop simulation speed").
  void AddActInertiaMatrixAboutAxis(int k, const Matrix6<T>& m, Matrix6<T>* out) const {
    switch (k) {
      case 0:
        return AddActInertiaMatrixAboutAxis<0>(m, out);
      case 1:
        return AddActInertiaMatrixAboutAxis<1>(m, out);
      default:
        return AddActInertiaMatrixAboutAxis<2>(m, out);
    }
  }

  template <typename U>
  SE3Tpl<U> cast() const {
    return SE3Tpl<U>(rotation_.template cast<U>(), translation_.template cast<U>());
  }

 private:
  template <int K>
  void AddActInertiaMatrixAboutAxis(const Matrix6<T>& m, Matrix6<T>* out) const {
    constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
    const T c = rotation_(a, a), s = rotation_(b, a);  // R e_a = c e_a + s e_b
    // Rows, then columns: x_a' = c x_a − s x_b, x_b' = s x_a + c x_b, in both 3-blocks.
    Matrix6<T> r = m;
    for (int j = 0; j < 6; ++j) {
      for (int o : {0, 3}) {
        const T xa = r(o + a, j), xb = r(o + b, j);
        r(o + a, j) = c * xa - s * xb;
        r(o + b, j) = s * xa + c * xb;
      }
    }
    for (int i = 0; i < 6; ++i) {
      for (int o : {0, 3}) {
        const T xa = r(i, o + a), xb = r(i, o + b);
        r(i, o + a) = c * xa - s * xb;
        r(i, o + b) = s * xa + c * xb;
      }
    }
    AddShiftedInertiaMatrix(r.template topLeftCorner<3, 3>(), r.template topRightCorner<3, 3>(),
                            r.template bottomRightCorner<3, 3>(), out);
  }

  // *out += T m Tᵀ with T = [[1, 0], [P, 1]], P = [p], for the rotated, symmetric m = [[a, b],
  // [bᵀ, c]]: the shift by p as cross products with p (P X = p × columns of X).
  void AddShiftedInertiaMatrix(const Matrix3<T>& a, const Matrix3<T>& b, const Matrix3<T>& c,
                               Matrix6<T>* out) const {
    const Vector3<T>& p = translation_;
    Matrix3<T> pa, pb;
    for (int k = 0; k < 3; ++k) {
      pa.col(k) = p.cross(a.col(k));
      pb.col(k) = p.cross(b.col(k));
    }
    const Matrix3<T> top_right = b + pa.transpose();
    // −(P A) P = rows p × (row k of P A).
    Matrix3<T> bottom_right = c + pb + pb.transpose();
    for (int k = 0; k < 3; ++k) {
      bottom_right.row(k) += p.cross(Vector3<T>(pa.row(k).transpose())).transpose();
    }
    out->template topLeftCorner<3, 3>() += a;
    out->template topRightCorner<3, 3>() += top_right;
    out->template bottomLeftCorner<3, 3>() += top_right.transpose();
    out->template bottomRightCorner<3, 3>() += bottom_right;
  }

 private:
  Matrix3<T> rotation_;
  Vector3<T> translation_;
};

using SE3 = SE3Tpl<double>;

}  // namespace caper::multibody
