#pragma once

// The discrete full-body dynamics (4) at one knot, as a templated functor for KnotConstraintSet.
//
// Eq. (4) of the paper stacks the equations of motion with the contact condition. As printed it has
// two typos: the lower-left block must be −J_s (not −J_sᵀ: the block multiplies q̈, so it is the
// Jacobian itself), and the right-hand side of its second row must be J̇_s·q̇ (the time derivative
// of J_s q̇ = 0 is J_s q̈ + J̇_s q̇ = 0). The corrected system is
//   H q̈ + C q̇ + g = B τ + B_f τ_f + J_sᵀ F_s,     J_s q̈ + J̇_s q̇ = 0.
// We transcribe it at dt with semi-implicit Euler (integration_residual.h advances q with v_{k+1}):
//   RNEA(q_k, v_k, a_k) − S τ_k − Σ_s J_s(q_k)ᵀ F_s,k  [+ d q̇ + f_c tanh(q̇/ε)] = 0,
// a_k = KnotAcceleration(v_k, v_{k+1}) of knot_step.h ((v_{k+1} − v_k)/dt; with the world-frame
// step the base's linear part is differenced in the world frame),
// and hold every stance foot at a fixed world point at position level (stance_foot_position.h),
// which implies the second row at the knots without its drift. J_s is the linear part of the foot
// frame's Jacobian in world axes, taken at the contact point p_f = foot centre − contact_depth·e_z
// (F_s acts there, world frame; the point moves with the centre as the sphere rolls), so
// J_sᵀF = [R_bᵀF; R_bᵀ((p_f − p_b) × F); (w_j × (p_f − p_j))·F per leg joint], evaluated from the
// body placements the RNEA has just computed.
// FullBodyDynamicsConstraint assembles the residual per knot from InverseDynamicsResidual
// ([x_k; v_k; v_{k+1}], 54 inputs), −τ_k (12, the model's joint order) and, per stance foot,
// −ContactGeneralizedForce ([x_k; F_s], 21 inputs): each part is differentiated by AutoDiff on its
// own small input. Output: the 18 generalized-force residuals (N, N·m). Joint friction (optional,
// eq. (4)'s B_f τ_f): viscous d and a smoothed Coulomb term f_c·tanh(q̇_{k+1}/ε) opposing the joint
// speed.

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/kinematics.h"
#include "models/multibody/model.h"
#include "models/multibody/rnea.h"
#include "optimization/full_body/knot_configuration.h"
#include "optimization/full_body/knot_step.h"

namespace caper::opt {

/// Per-knot data the full-body functors read (shared by all sets of one transcription).
struct FullBodyKnotData {
  const multibody::Model* model = nullptr;
  double dt = 0.01;                                   // the knot step, unless interval_dt is set
  std::vector<double> interval_dt;                    // per interval k = 0..N−1 (empty: dt)
  std::vector<Eigen::Matrix3d> reference_rotation;    // R_ref,k, k = 0..N
  std::vector<Eigen::Vector4d> reference_quaternion;  // its quaternion (x, y, z, w)
  std::vector<Eigen::Vector3d> reference_com;         // SRB COM p_ref,k
  Eigen::VectorXd final_joints;                       // q_N^d (12)
  double joint_damping = 0.0;                         // d (N·m·s/rad), 0 = off
  double joint_coulomb = 0.0;                         // f_c (N·m), 0 = off
  double coulomb_smoothing = 0.05;                    // ε (rad/s)
  bool world_frame_step = false;                      // the step of knot_step.h
  /// How far below the foot frame's origin (world −z) a stance force acts: the foot sphere's
  /// radius, where the sphere touches flat ground and where the plant applies its contact force.
  /// At the sphere's centre instead, a stance force's arm is off by r (benchmarks/RESULTS.md,
  /// "Robustness", the contact point). 0: at the frame's origin.
  double contact_depth = 0.0;

  /// The world point where a stance force on the foot at world position `foot` acts.
  template <typename T>
  Eigen::Matrix<T, 3, 1> ContactPoint(const Eigen::Matrix<T, 3, 1>& foot) const {
    Eigen::Matrix<T, 3, 1> point = foot;
    point.z() -= T(contact_depth);
    return point;
  }

  /// The step of interval k (from knot k to k + 1).
  double Dt(int k) const { return interval_dt.empty() ? dt : interval_dt[k]; }

  /// The model's q at knot k from its 18 knot coordinates (the first 18 entries of x).
  template <typename T, typename Derived>
  multibody::VectorX<T> Configuration(int k, const Eigen::MatrixBase<Derived>& x) const {
    return ConfigurationFromKnot<T>(reference_quaternion[k], x, 0);
  }
};

/// RNEA(q_k, v_k, a_k) [+ joint friction] of inputs [x_k; v_k; v_{k+1}] (54), a_k of knot_step.h.
struct InverseDynamicsResidual {
  static constexpr int kInputSize = kFbKnotSize + 2 * kFbVelocitySize;
  static constexpr int kOutputSize = kFbVelocitySize;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;  // the transcription knot of each row block

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    const KnotVelocity<T> v_fixed = x.template segment<kFbVelocitySize>(kFbKnotSize);
    const KnotVelocity<T> v_next_fixed =
        x.template segment<kFbVelocitySize>(kFbKnotSize + kFbVelocitySize);
    const multibody::VectorX<T> v = v_fixed, v_next = v_next_fixed;
    const multibody::VectorX<T> a =
        KnotAcceleration<T>(v_fixed, v_next_fixed, data->Dt(knots[j]), data->world_frame_step);
    y = multibody::Rnea(model, FullBodyWorkspace<T>(model), q, v, a);
    if (data->joint_damping > 0.0 || data->joint_coulomb > 0.0) {
      using std::tanh;
      for (int i = 0; i < kFbJoints; ++i) {
        const T speed = v_next[6 + i];
        y[6 + i] += T(data->joint_damping) * speed +
                    T(data->joint_coulomb) * tanh(speed / T(data->coulomb_smoothing));
      }
    }
  }
};

/// A per-(knot, stance foot) functor (ContactGeneralizedForce, ContactWrench) for `knots`, any
/// sequence of items with `interval` and `foot_frames`: one entry per stance foot, knot by knot.
template <class Functor, class Knots>
Functor PerStanceFoot(std::shared_ptr<const FullBodyKnotData> data, const Knots& knots) {
  Functor f;
  f.data = std::move(data);
  for (const auto& k : knots) {
    for (const int frame : k.foot_frames) {
      f.knots.push_back(k.interval);
      f.foot_frames.push_back(frame);
    }
  }
  return f;
}

/// J_s(q_k)ᵀ F of one foot, inputs [x_k (18); F (3, world)], output 18 (see the header comment).
struct ContactGeneralizedForce {
  static constexpr int kInputSize = kFbKnotSize + 3;
  static constexpr int kOutputSize = kFbVelocitySize;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;        // per (knot, foot) entry
  std::vector<int> foot_frames;  // per entry

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    multibody::ForwardKinematics(model, work, q);
    const Eigen::Matrix<T, 3, 1> force = x.template segment<3>(kFbKnotSize);
    const multibody::Frame& frame = model.frames[foot_frames[j]];
    const Eigen::Matrix<T, 3, 1> foot =
        data->ContactPoint<T>(multibody::FramePosition(model, work, foot_frames[j]));
    y.setZero();
    for (const int b : model.support[frame.body]) {
      const int iv = model.idx_v[b];
      const Eigen::Matrix<T, 3, 3>& r = work.oMi[b].rotation();
      const Eigen::Matrix<T, 3, 1> arm = foot - work.oMi[b].translation();
      if (model.joint_type[b] == multibody::JointType::kFree) {
        y.template segment<3>(iv) = r.transpose() * force;
        y.template segment<3>(iv + 3) = r.transpose() * arm.cross(force);
      } else {
        const Eigen::Matrix<T, 3, 1> w = r * model.joint_axis[b].template cast<T>();
        y[iv] = w.cross(arm).dot(force);
      }
    }
  }
};

}  // namespace caper::opt
