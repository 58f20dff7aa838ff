#pragma once

// The step between two knots of the full-body transcription: one definition for the integration
// residual, the dynamics residual and its analytic Jacobian, the initial guess and the plan check.
// Two steps, chosen by FullBodyOptions::world_frame_step (`world_frame` below):
//
// - false (the default): the model's Integrate, q_{k+1} = q_k Exp(v_{k+1} dt) (the SE(3)
//   exponential of the body twist), with a = (v_{k+1} − v_k)/dt.
// - true: the base advances on SO(3) × R³ with semi-implicit Euler in the world frame,
//   R_{k+1} = R_k Exp(ω_{k+1} dt),   p_{k+1} = p_k + R_{k+1} ν_{k+1} dt,
// and the dynamics (4) reads the spatial acceleration (Pinocchio's free-flyer convention, the
// derivative of the body twist [ν; ω]) whose linear part is the world finite difference of the base
// velocity u = R ν seen in frame k, minus the frame's own turn:
//   a_lin = R_kᵀ(u_{k+1} − u_k)/dt − ω_k × ν_k = (Exp(ω_{k+1} dt) ν_{k+1} − ν_k)/dt − ω_k × ν_k,
//   a_ang = (ω_{k+1} − ω_k)/dt,   a_joints = (q̇_{k+1} − q̇_k)/dt.
// What it changes: the body-frame difference of the SE(3) step turns the velocity with the body,
// so a body spinning at ω gains ~(ω dt)²/2 of its momentum per step in the wrong direction, and
// the SE(3) exponential bends the step by ω dt/2 (0.1 rad at the double flips' 20 rad/s). With
// the world-frame step a rigid body in free fall follows u_{k+1} = u_k + g dt,
// p_{k+1} = p_k + u_{k+1} dt exactly, whatever it spins. On the double barrel roll
// (benchmarks/RESULTS.md, "The double barrel roll's sideways impulse") it alone leaves most of
// the plan's momentum drift in flight (the legs' velocity products, evaluated at knot k only,
// remain); with the momentum-balance base rows (centroidal_momentum_residual.h) the drift is
// gone. Both are options, off by default.

#include <Eigen/Core>

#include "framework/math/so3.h"
#include "optimization/full_body/knot_configuration.h"

namespace caper::opt {

template <typename T>
using KnotVelocity = Eigen::Matrix<T, kFbVelocitySize, 1>;

/// The acceleration the dynamics reads between velocities v (knot k) and v_next (k + 1).
template <typename T>
KnotVelocity<T> KnotAcceleration(const KnotVelocity<T>& v, const KnotVelocity<T>& v_next, double dt,
                                 bool world_frame) {
  KnotVelocity<T> a = (v_next - v) / T(dt);
  if (!world_frame) return a;
  const T inv_dt(1.0 / dt);
  const Eigen::Matrix<T, 3, 1> nu = v.template head<3>(), omega = v.template segment<3>(3);
  const Eigen::Matrix<T, 3, 1> nu_next = v_next.template head<3>();
  const Eigen::Matrix<T, 3, 1> turn = v_next.template segment<3>(3) * T(dt);
  a.template head<3>() = (math::Exp(turn) * nu_next - nu) * inv_dt - omega.cross(nu);
  return a;
}

/// The derivatives of KnotAcceleration beyond ∓I/dt, which touch only the base's linear rows:
///   ∂a/∂v_k = −I/dt + [e; 0],   ∂a/∂v_{k+1} = I/dt + [e_next; 0],
/// e, e_next 3 × 6 over the base's [ν; ω]: e = [−[ω]×, [ν]×] (of −ω × ν), and
/// e_next = [(E − I)/dt, −E [ν']× J_r(ω' dt)] (of E ν'/dt, E = Exp(ω' dt)).
/// Both zero for the SE(3) step.
template <typename T>
void KnotAccelerationBaseTerms(const KnotVelocity<T>& v, const KnotVelocity<T>& v_next, double dt,
                               bool world_frame, Eigen::Matrix<T, 3, 6>& e,
                               Eigen::Matrix<T, 3, 6>& e_next) {
  if (!world_frame) {
    e.setZero();
    e_next.setZero();
    return;
  }
  const Eigen::Matrix<T, 3, 1> turn = v_next.template segment<3>(3) * T(dt);
  const Eigen::Matrix<T, 3, 3> exp = math::Exp(turn);
  e.template leftCols<3>() = -math::Hat(Eigen::Matrix<T, 3, 1>(v.template segment<3>(3)));
  e.template rightCols<3>() = math::Hat(Eigen::Matrix<T, 3, 1>(v.template head<3>()));
  e_next.template leftCols<3>() = (exp - Eigen::Matrix<T, 3, 3>::Identity()) / T(dt);
  e_next.template rightCols<3>() = -exp *
                                   math::Hat(Eigen::Matrix<T, 3, 1>(v_next.template head<3>())) *
                                   math::RightJacobian(turn);
}

/// q_{k+1} from q_k (model layout: [p; quaternion (x, y, z, w); 12 joints]) and v_{k+1}.
inline Eigen::VectorXd KnotStepConfiguration(const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& v_next, double dt,
                                             bool world_frame) {
  Eigen::VectorXd q_next = q;
  const Eigen::Matrix3d r = math::QuaternionToRotation(Eigen::Vector4d(q.segment<4>(3)));
  const Eigen::Vector3d turn = v_next.segment<3>(3) * dt;
  const Eigen::Matrix3d r_next = r * math::Exp(turn);
  // The SE(3) exponential moves the origin by R J_l(ω dt) ν dt, J_l(φ) = J_r(−φ).
  const Eigen::Matrix3d moves =
      world_frame ? r_next : Eigen::Matrix3d(r * math::RightJacobian(Eigen::Vector3d(-turn)));
  q_next.head<3>() += moves * v_next.head<3>() * dt;
  q_next.segment<4>(3) = math::RotationToQuaternion(r_next);
  q_next.tail<kFbJoints>() += v_next.tail<kFbJoints>() * dt;
  return q_next;
}

/// The v_{k+1} with KnotStepConfiguration(q, v_{k+1}, dt) = q_next (base turn below π).
inline Eigen::VectorXd KnotStepVelocity(const Eigen::VectorXd& q, const Eigen::VectorXd& q_next,
                                        double dt, bool world_frame) {
  Eigen::VectorXd v(kFbVelocitySize);
  const Eigen::Matrix3d r = math::QuaternionToRotation(Eigen::Vector4d(q.segment<4>(3)));
  const Eigen::Matrix3d r_next = math::QuaternionToRotation(Eigen::Vector4d(q_next.segment<4>(3)));
  const Eigen::Vector3d turn = math::Log(Eigen::Matrix3d(r.transpose() * r_next));
  const Eigen::Vector3d step = q_next.head<3>() - q.head<3>();
  v.head<3>() = (world_frame ? Eigen::Vector3d(r_next.transpose() * step)
                             : Eigen::Vector3d(math::RightJacobianInverse(Eigen::Vector3d(-turn)) *
                                               (r.transpose() * step))) /
                dt;
  v.segment<3>(3) = turn / dt;
  v.tail<kFbJoints>() = (q_next.tail<kFbJoints>() - q.tail<kFbJoints>()) / dt;
  return v;
}

}  // namespace caper::opt
