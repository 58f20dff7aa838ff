#pragma once

// The base rows of the dynamics (4) as the balance of the whole-body centroidal momentum
// h = [linear; angular about the COM] (world axes) over one interval, an option of
// FullBodyTranscription (FullBodyBaseDynamics::kMomentumBalance):
//   (h(q_{k+1}, v_{k+1}) − h(q_k, v_k)) / dt − [m g; 0] − Σ_s [F_s; (p_s(q_k) − c(q_k)) × F_s] = 0.
// The six base rows of the RNEA equal ḣ in the continuum, so this is (4) again as dt → 0. At
// dt = 10 ms the RNEA rows, which evaluate the velocity products at (q_k, v_k) alone, let a flip's
// last push (the roll rate 5 to 17 rad/s in 40 ms, the legs at 21 rad/s) keep the double barrel
// roll's sideways momentum through 1.8 N·s of its own lateral push and gain 8 % of roll momentum
// in free flight, which the plant does not do (benchmarks/RESULTS.md, "The double barrel roll's
// sideways impulse"). Differencing h itself is exact for any motion between the knots: only the
// contact impulse is approximated (F_s held over the interval, its arm at q_k), and in flight the
// momentum is conserved exactly at the knots.
// With com_step (CentroidalMomentumConstraint) the base position follows the COM too:
//   c(q_{k+1}) − c(q_k) − dt (l_k + l_{k+1}) / (2m) = 0,   l the linear part of h,
// in place of the base-position rows of the configuration update (integration_residual.h). Those
// move the base by v_{k+1}'s body velocity, which agrees with the COM's momentum only to O(dt).
// With l linear in time in flight (the balance above), the trapezoid puts the knots' COM on the
// exact parabola of gravity (an option, off by default: FullBodyOptions::com_step).
// KnotMomentum: h and c at one knot (CentroidalMomentumConstraint differences them). ContactWrench:
// inputs [x_k; F_s] (21), output the wrench [F; (p_s − c) × F], with p_s the contact point
// (FullBodyKnotData::ContactPoint, where the RNEA rows apply F_s too).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/center_of_mass.h"
#include "models/multibody/centroidal.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

/// [h(q_k, v_k); c(q_k)] of one knot, a function of x_k (18 inputs) at the knot's velocity
/// `*velocity` (∂h/∂v is the centroidal momentum matrix A_g(q_k), computed directly: AutoDiff over
/// x_k only is a quarter of the cost of differentiating the interval's 72 inputs at once). The
/// call's knot argument is the transcription knot k.
struct KnotMomentum {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = 9;

  std::shared_ptr<const FullBodyKnotData> data;
  const Eigen::Matrix<double, kFbVelocitySize, 1>* velocity = nullptr;

  template <class T>
  void operator()(int k, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(k, x);
    const multibody::VectorX<T> v = velocity->template cast<T>();
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    y.template head<6>() = multibody::CentroidalMomentum(model, work, q, v);  // fills work.com
    y.template tail<3>() = work.com;
  }
};

struct ContactWrench {
  static constexpr int kInputSize = kFbKnotSize + 3;
  static constexpr int kOutputSize = 6;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;        // per (knot, foot) entry
  std::vector<int> foot_frames;  // per entry

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    const Eigen::Matrix<T, 3, 1> com = multibody::CenterOfMass(model, work, q);  // runs the FK
    const Eigen::Matrix<T, 3, 1> foot =
        data->ContactPoint<T>(multibody::FramePosition(model, work, foot_frames[j]));
    const Eigen::Matrix<T, 3, 1> force = x.template segment<3>(kFbKnotSize);
    y.template head<3>() = force;
    y.template tail<3>() = (foot - com).cross(force);
  }

  /// The same with its Jacobian in closed form: ∂/∂F = [I; [p_s − c]×], ∂/∂x_k of the moment
  /// −[F]× (J_s − J_c) mapped by KnotCoordinateDerivative (J_s the foot frame's linear
  /// LOCAL_WORLD_ALIGNED rows, which the contact point shares: it is the frame's origin shifted
  /// by a constant world vector; J_c the COM Jacobian), zero for the force rows.
  void ValueAndJacobian(int j, const Eigen::Matrix<double, kInputSize, 1>& x,
                        Eigen::Matrix<double, kOutputSize, 1>& y,
                        Eigen::Matrix<double, kOutputSize, kInputSize>& jacobian) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<double> q = data->Configuration<double>(knots[j], x);
    multibody::Data& work = FullBodyWorkspace<double>(model);
    const multibody::Matrix3X<double>& com_jacobian =
        multibody::CenterOfMassJacobian(model, work, q);  // runs the FK
    const Eigen::Vector3d arm =
        data->ContactPoint<double>(multibody::FramePosition(model, work, foot_frames[j])) -
        work.com;
    const Eigen::Vector3d force = x.segment<3>(kFbKnotSize);
    y.head<3>() = force;
    y.tail<3>() = arm.cross(force);
    jacobian.setZero();
    jacobian.block<3, 3>(0, kFbKnotSize).setIdentity();
    jacobian.block<3, 3>(3, kFbKnotSize) = math::Hat(arm);
    const Eigen::Matrix<double, 3, kFbVelocitySize> d_tangent =
        -math::Hat(force) * (FrameLinearJacobian(model, work, foot_frames[j]) - com_jacobian);
    KnotCoordinateDerivative(q.segment<4>(3), x.segment<3>(3), d_tangent,
                             jacobian.block<3, kFbKnotSize>(3, 0));
  }
};

}  // namespace caper::opt
