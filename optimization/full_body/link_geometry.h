#pragma once

// The geometric constraints of §II-C at one knot, from the model's collision shapes:
// (ii) clearance: the height (world z) of every collision point, minus its radius: each knee and
//      foot sphere centre and the eight corners of the trunk box (a box's lowest point is a
//      corner). The transcription bounds each row below by the terrain height under the point plus
//      a margin (rows of feet in stance are left free: those feet are held on the terrain).
// (i) self-collision: squared distances between the knee and foot spheres of neighbouring legs
//      (left/right and front/rear pairs), bounded below by (r_1 + r_2 + margin)²; and each foot
//      sphere outside the trunk, as Σ_i (p_i / a_i)⁸ ≥ 1 in the trunk frame with semi-axes
//      a_i = 3^{1/8}·(h_i + r + margin) (h the box half extents): that superellipsoid contains the
//      grown box, so the row is conservative and smooth.
// Inputs: x_k (18). Outputs: kPoints + kPairs + kTrunkPoints rows.

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/kinematics.h"
#include "optimization/full_body/dynamics_residual.h"

namespace caper::opt {

/// A point on a body (for clearance: a sphere centre with its radius, or a box corner, radius 0).
struct BodyPoint {
  int body = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // in the body frame
  double radius = 0.0;
};

template <int kPoints, int kPairs, int kTrunkPoints>
struct LinkGeometry {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = kPoints + kPairs + kTrunkPoints;

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;
  std::array<BodyPoint, kPoints> points;
  std::array<std::array<int, 2>, kPairs> pairs;  // indices into points
  std::array<int, kTrunkPoints> trunk_points;    // indices into points
  int trunk_body = 1;
  Eigen::Vector3d trunk_center = Eigen::Vector3d::Zero();     // in the trunk body frame
  Eigen::Vector3d trunk_semi_axes = Eigen::Vector3d::Ones();  // a_i (grown box, see above)

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q =
        ConfigurationFromKnot<T>(data->reference_quaternion[knots[j]], x, 0);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    multibody::ForwardKinematics(model, work, q);
    std::array<Eigen::Matrix<T, 3, 1>, kPoints> world;
    for (int i = 0; i < kPoints; ++i) {
      world[i] = work.oMi[points[i].body].ActPoint(points[i].point.template cast<T>());
      y[i] = world[i].z() - T(points[i].radius);
    }
    for (int i = 0; i < kPairs; ++i) {
      y[kPoints + i] = (world[pairs[i][0]] - world[pairs[i][1]]).squaredNorm();
    }
    const auto& trunk = work.oMi[trunk_body];
    for (int i = 0; i < kTrunkPoints; ++i) {
      const Eigen::Matrix<T, 3, 1> local =
          trunk.rotation().transpose() * (world[trunk_points[i]] - trunk.translation()) -
          trunk_center.template cast<T>();
      T sum(0);
      for (int c = 0; c < 3; ++c) {
        const T u = local[c] / T(trunk_semi_axes[c]);
        const T u2 = u * u;
        sum += u2 * u2 * u2 * u2;
      }
      y[kPoints + kPairs + i] = sum;
    }
  }
};

}  // namespace caper::opt
