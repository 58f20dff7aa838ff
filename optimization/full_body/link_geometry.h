#pragma once

// The geometric constraints of §II-C at one knot, from the model's collision shapes:
// (ii) clearance: the height of every collision point above the terrain under it, minus its
//      radius: each knee and foot sphere centre and the eight corners of the trunk box (a box's
//      lowest point is a corner). The terrain is the ground and, over each platform, its top times
//      a smooth step, σ((h_x + g − |x − c_x|)/w)·σ((h_y + g − |y − c_y|)/w) (σ the logistic
//      function, w = edge_width, g = edge_growth = 5w: the step is 0.993 of the top at the true
//      edge, 0.7 % of it 10w beyond and < 1e-4 from 15w on), the largest over the platforms. The
//      row follows the point across an edge (a height bound fixed from the initial guess let the
//      lateral jump down's near feet cut the box's corner once the solution lagged the guess).
//      Known limit: g ignores the sphere's radius and the box's height, so a sphere touching a
//      tall box's side wall sees less than the top (on the 2 m box, up to ~6 cm below it at a
//      1 cm overlap). A growth of r + w·ln(top/2 mm) closes that; tried, it moved the lateral
//      jump down's landing to 0.123 m from the target (the 0.1 m test fails), so not yet kept.
//      The transcription bounds each row below by a margin (rows of feet in stance are left free:
//      they are held on the terrain).
// (i) self-collision: squared distances between the knee and foot spheres of neighbouring legs
//      (left/right and front/rear pairs), bounded below by (r_1 + r_2 + margin)²; and each foot
//      sphere outside the trunk, as Σ_i (p_i / a_i)⁸ ≥ 1 in the trunk frame with semi-axes
//      a_i = 3^{1/8}·(h_i + r + margin) (h the box half extents): that superellipsoid contains the
//      grown box, so the row is conservative and smooth.
// Inputs: x_k (18). Outputs: kPoints + kPairs + kTrunkPoints rows. The base height p_z enters
// only the clearance rows, linearly (PartialHessianKnotSet's kLinearInputs); p_x, p_y move the
// points over the terrain's edges.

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

/// A platform's footprint for the clearance rows: centre, half extents (m) and top height (m).
struct PlatformFootprint {
  double center_x = 0.0, center_y = 0.0;
  double half_x = 0.0, half_y = 0.0;
  double top = 0.0;
};

/// The smooth terrain height of (ii) at (x, y).
template <class T>
T SmoothTerrainHeight(const std::vector<PlatformFootprint>& platforms, double edge_width,
                      double edge_growth, const T& x, const T& y) {
  using std::exp;
  using std::sqrt;
  // σ(u/w), evaluated without overflow for either sign of u (exp of a large positive argument
  // would turn the AutoDiff derivative into inf/inf).
  auto step = [&](const T& distance_inside) {
    const T u = distance_inside / edge_width;
    if (u >= 0.0) return T(1.0 / (1.0 + exp(-u)));
    const T e = exp(u);
    return T(e / (1.0 + e));
  };
  // |·| smoothed (1 mm) so that the row is differentiable at a footprint's centre line too.
  auto abs = [](const T& u) { return sqrt(u * u + 1e-6); };
  T h(0);
  for (const PlatformFootprint& p : platforms) {
    const T inside_x = (p.half_x + edge_growth) - abs(x - p.center_x);
    const T inside_y = (p.half_y + edge_growth) - abs(y - p.center_y);
    const T platform = p.top * step(inside_x) * step(inside_y);
    if (platform > h) h = platform;  // the largest: stacked footprints do not add up
  }
  return h;
}

template <int kPoints, int kPairs, int kTrunkPoints>
struct LinkGeometry {
  static constexpr int kInputSize = kFbKnotSize;
  static constexpr int kOutputSize = kPoints + kPairs + kTrunkPoints;
  static constexpr std::array<int, 17> kHessianInputs{0,  1,  3,  4,  5,  6,  7,  8, 9,
                                                      10, 11, 12, 13, 14, 15, 16, 17};
  static constexpr std::array<int, 1> kLinearInputs{2};

  std::shared_ptr<const FullBodyKnotData> data;
  std::vector<int> knots;
  std::array<BodyPoint, kPoints> points;
  std::array<std::array<int, 2>, kPairs> pairs;  // indices into points
  std::array<int, kTrunkPoints> trunk_points;    // indices into points
  int trunk_body = 1;
  Eigen::Vector3d trunk_center = Eigen::Vector3d::Zero();     // in the trunk body frame
  Eigen::Vector3d trunk_semi_axes = Eigen::Vector3d::Ones();  // a_i (grown box, see above)
  std::vector<PlatformFootprint> platforms;                   // empty: flat ground
  double edge_width = 0.005;                                  // w (m)
  double edge_growth = 0.025;                                 // g (m)

  template <class T>
  void operator()(int j, const Eigen::Matrix<T, kInputSize, 1>& x,
                  Eigen::Matrix<T, kOutputSize, 1>& y) const {
    const multibody::Model& model = *data->model;
    const multibody::VectorX<T> q = data->Configuration<T>(knots[j], x);
    multibody::DataTpl<T>& work = FullBodyWorkspace<T>(model);
    multibody::ForwardKinematics(model, work, q);
    std::array<Eigen::Matrix<T, 3, 1>, kPoints> world;
    for (int i = 0; i < kPoints; ++i) {
      world[i] = work.oMi[points[i].body].ActPoint(points[i].point.template cast<T>());
      y[i] = world[i].z() - T(points[i].radius) -
             SmoothTerrainHeight(platforms, edge_width, edge_growth, world[i].x(), world[i].y());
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
