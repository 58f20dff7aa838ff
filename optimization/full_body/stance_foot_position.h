#pragma once

// A stance foot held in place at position level: the world position of the foot frame's origin
// (the centre of the foot sphere), bounded above and below by the same point (the contact point
// plus the sphere radius along the terrain normal). Inputs: x_k (18). Output: 3 (m).
//
// Rolling (rolling_radius = r > 0, the sphere's radius): the sphere rolls on the ground
// without slipping, as the plant's friction, which acts on the velocity of the sphere's lowest
// material point, makes it. What is held is y = p + r e_z × φ, φ = Log(R_f R̄ᵀ) the foot frame's
// world rotation since R̄ (its orientation in the initial guess at the stance's first knot). Then
// ẏ = v + r e_z × J_l⁻¹(φ) ω, and the lowest point's velocity v + r e_z × ω is zero exactly for a
// turn about a fixed axis (J_l⁻¹(φ) φ = φ), to second order in φ otherwise. A pinned centre
// instead slides that point at r·ω, and the plant's feet roll away from where the plan holds
// them (benchmarks/RESULTS.md, "Robustness", the contact point).
//
// Its Jacobian is analytic (FirstOrderKnotSet takes it instead of AutoDiff): with the model's
// tangent at q = (p, R_ref Exp(δ), q_j) (base velocity and rate in the base frame), the foot's
// world velocity is J_lin ν for the linear rows J_lin of its LOCAL_WORLD_ALIGNED frame Jacobian,
// and x's coordinates move that tangent by blockdiag(Rᵀ, J_r(δ), I): ∂p/∂x = J_lin ·
// blockdiag(Rᵀ, J_r(δ), I) (KnotCoordinateDerivative). Forward-mode AutoDiff through the
// whole model's kinematics (18 directions) took 7.4 ms of a 19 ms Jacobian evaluation on the
// barrel roll, the most of any block. Rolling adds r [e_z]× J_l⁻¹(φ) J_ang to J_lin (J_ang the
// frame's world angular rows; Exp(ω dt) R R̄ᵀ moves φ by J_l⁻¹(φ) ω dt, J_l⁻¹(φ) = J_r⁻¹(−φ)).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "framework/math/so3.h"
#include "models/multibody/kinematics.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

struct StanceFootPosition {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = 3;
  static constexpr auto kHessianInputs = kFbRotationAndJointInputs;
  static constexpr auto kLinearInputs = kFbPositionInputs;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;        // k of each row block
  std::vector<int> foot_frames;  // the foot of each row block
  /// r: 0 holds the centre, > 0 rolls the sphere (the header comment).
  double rolling_radius = 0.0;
  /// R̄ of each row block (rolling only).
  std::vector<Eigen::Matrix3d> rest_rotations;

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    multibody::ForwardKinematics(model, work, q);
    y = multibody::FramePosition(model, work, foot_frames[j]);
    if (rolling()) y += T(rolling_radius) * Eigen::Matrix<T, 3, 1>::UnitZ().cross(Roll(work, j));
  }

  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, kOutputSize, 1>& y,
                        Eigen::Matrix<double, kOutputSize, kInputSize>& jacobian) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<double> q = data->Configuration<double>(knots[j], x);
    multibody::Data& work = FullBodyWorkspace<double>(model);
    multibody::ForwardKinematics(model, work, q);
    y = multibody::FramePosition(model, work, foot_frames[j]);
    if (!rolling()) {
      KnotCoordinateDerivative(q.segment<4>(3), x.segment<3>(3),
                               FrameLinearJacobian(model, work, foot_frames[j]), jacobian);
      return;
    }
    const multibody::Matrix6X<double>& frame_jacobian =
        FrameWorldJacobian(model, work, foot_frames[j]);
    const Eigen::Vector3d phi = Roll(work, j);
    const Eigen::Matrix3d roll =
        rolling_radius * math::Hat(Eigen::Vector3d::UnitZ()) * math::RightJacobianInverse(-phi);
    y += rolling_radius * Eigen::Vector3d::UnitZ().cross(phi);
    const Eigen::Matrix<double, 3, kFbVelocitySize> d_tangent =
        frame_jacobian.topRows<3>() + roll * frame_jacobian.bottomRows<3>();
    KnotCoordinateDerivative(q.segment<4>(3), x.segment<3>(3), d_tangent, jacobian);
  }

  bool rolling() const { return rolling_radius > 0.0; }

  /// φ = Log(R_f R̄ᵀ) of row block j, from `work`'s body placements.
  template <class T>
  Eigen::Matrix<T, 3, 1> Roll(multibody::DataTpl<T>& work, int j) const {
    const Eigen::Matrix<T, 3, 3> rotation =
        multibody::UpdateFramePlacement(*data->model, work, foot_frames[j]).rotation();
    return math::Log(
        Eigen::Matrix<T, 3, 3>(rotation * rest_rotations[j].transpose().template cast<T>()));
  }
};

}  // namespace caper::opt
