#pragma once

// The workspace of the multibody algorithms, created from a Model and preallocated so that the
// double-precision algorithms do not touch the heap. Templated on the scalar so that the same code
// runs with Eigen's AutoDiffScalar. Per-joint arrays have model.njoints entries (0 = world).
//
// Frames: oMi[i] is body i's placement in the world; liMi[i] its placement in its parent body.
// v[i], a[i] are body i's spatial velocity/acceleration in body i's frame (linear first); a_gf[i]
// is the acceleration with gravity folded in (a - g), as used by the inverse dynamics.

#include <type_traits>
#include <vector>

#include <Eigen/Cholesky>

#include "models/multibody/model.h"

namespace caper::multibody {

/// The workspace of the algorithms for one model: sized for it, and holding its bodies' inertia
/// matrices (I_body). It belongs to the model it was made from: after changing the model (a
/// payload by AddPointMass), make a new one.
template <typename T>
class DataTpl {
 public:
  explicit DataTpl(const Model& model);

  std::vector<SE3Tpl<T>> oMi, liMi;
  std::vector<SE3Tpl<T>> oMf;  ///< per frame: placement in the world (UpdateFramePlacements)
  std::vector<Vector6<T>> v, a, a_gf, f;
  VectorX<T> tau;      ///< RNEA output (size nv)
  VectorX<T> ddq;      ///< ABA output (size nv)
  MatrixX<T> M;        ///< CRBA output, both triangles filled (nv x nv)
  VectorX<T> zero_nv;  ///< nv zeros, for algorithms that run others with a zero input

  // Composite rigid-body inertias: in the body frame (CRBA) and in the world frame (centroidal).
  std::vector<SpatialInertiaTpl<T>> Ycrb, oYcrb;

  // ABA workspace: articulated inertias and bias forces (body frame), velocity-product
  // accelerations c, and the joint-space quantities U = IA S, D^-1, u = tau - S^T pA; for a free
  // joint (S = I) the Cholesky factor of D = IA instead of D^-1.
  std::vector<Matrix6<T>> IA, U, Dinv;
  std::vector<Eigen::LLT<Matrix6<T>>> D_llt;
  // A default LLT leaves its status uninitialized, which copying a Data (a plant's workspace)
  // would read: for double each starts as the factor of the identity (Eigen's LLT does not
  // compute for AutoDiff scalars, whose Data are not copied).
  static std::vector<Eigen::LLT<Matrix6<T>>> FactoredIdentities(int n) {
    std::vector<Eigen::LLT<Matrix6<T>>> out(static_cast<std::size_t>(n));
    if constexpr (std::is_floating_point_v<T>) {
      for (auto& llt : out) llt.compute(Matrix6<T>::Identity());
    }
    return out;
  }
  std::vector<Vector6<T>> pA, c, u;
  /// Each body's spatial inertia as a 6x6 matrix (the model's, in the body frame): ABA's
  /// starting articulated inertia, made once.
  std::vector<Matrix6<T>> I_body;

  // Centre of mass (world) and its Jacobian (3 x nv); per-subtree mass and first moment (world).
  Vector3<T> com;
  Matrix3X<T> Jcom;
  std::vector<T> subtree_mass;
  std::vector<Vector3<T>> subtree_first_moment;

  // Centroidal momentum [linear; angular about the CoM] (world-aligned) and its matrix (6 x nv).
  Vector6<T> hg;
  Matrix6X<T> Ag;

  // A frame Jacobian (6 x nv): the workspace of the algorithms that need one (leg IK).
  Matrix6X<T> J;
};

using Data = DataTpl<double>;

extern template class DataTpl<double>;

template <typename T>
DataTpl<T>::DataTpl(const Model& model)
    : oMi(model.njoints),
      liMi(model.njoints),
      oMf(model.frames.size()),
      v(model.njoints, Vector6<T>::Zero()),
      a(model.njoints, Vector6<T>::Zero()),
      a_gf(model.njoints, Vector6<T>::Zero()),
      f(model.njoints, Vector6<T>::Zero()),
      tau(VectorX<T>::Zero(model.nv)),
      ddq(VectorX<T>::Zero(model.nv)),
      M(MatrixX<T>::Zero(model.nv, model.nv)),
      zero_nv(VectorX<T>::Zero(model.nv)),
      Ycrb(model.njoints),
      oYcrb(model.njoints),
      IA(model.njoints, Matrix6<T>::Zero()),
      U(model.njoints, Matrix6<T>::Zero()),
      Dinv(model.njoints, Matrix6<T>::Zero()),
      D_llt(FactoredIdentities(model.njoints)),
      pA(model.njoints, Vector6<T>::Zero()),
      c(model.njoints, Vector6<T>::Zero()),
      u(model.njoints, Vector6<T>::Zero()),
      com(Vector3<T>::Zero()),
      Jcom(Matrix3X<T>::Zero(3, model.nv)),
      subtree_mass(model.njoints, T(0)),
      subtree_first_moment(model.njoints, Vector3<T>::Zero()),
      hg(Vector6<T>::Zero()),
      Ag(Matrix6X<T>::Zero(6, model.nv)),
      J(Matrix6X<T>::Zero(6, model.nv)) {
  I_body.reserve(model.njoints);
  for (int i = 0; i < model.njoints; ++i) {
    I_body.push_back(model.inertia[i].template cast<T>().Matrix());
  }
}

}  // namespace caper::multibody
