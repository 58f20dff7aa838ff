#include "optimization/full_body/plan_physics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/QR>

#include "models/multibody/centroidal.h"
#include "models/multibody/kinematics.h"

namespace caper::opt {

PlanPhysics CheckPlanPhysics(const multibody::Model& model, const JointPlan& plan,
                             const PlanContactPoints& contacts, const PlanPhysicsBounds& bounds) {
  const int k_count = plan.num_knots();
  const std::string where = "CheckPlanPhysics: plan '" + plan.task + "'";
  if (plan.q.rows() != model.nq || plan.v.rows() != model.nv ||
      plan.contact_forces.rows() != 3 * plan.num_feet()) {
    throw std::invalid_argument(where + " has " + std::to_string(plan.q.rows()) +
                                " positions and " + std::to_string(plan.v.rows()) +
                                " velocities for a model of " + std::to_string(model.nq) + " and " +
                                std::to_string(model.nv));
  }
  if (static_cast<int>(contacts.foot_frames.size()) != plan.num_feet()) {
    throw std::invalid_argument(where + " has " + std::to_string(plan.num_feet()) + " feet but " +
                                std::to_string(contacts.foot_frames.size()) + " contact frames");
  }
  std::vector<int> frames;
  for (const std::string& name : contacts.foot_frames) {
    if (!model.HasFrame(name)) throw std::invalid_argument(where + ": no frame '" + name + "'");
    frames.push_back(model.FrameIndex(name));
  }
  multibody::Data data(model);
  const double mass = model.TotalMass();
  const Eigen::Vector3d gravity = model.gravity;
  // The COM, the centroidal momentum [linear; angular about the COM] and the contact forces'
  // moment about the COM at every knot.
  Eigen::Matrix3Xd com(3, k_count);
  Eigen::Matrix<double, 6, Eigen::Dynamic> momentum(6, k_count);
  Eigen::Matrix3Xd contact_moment = Eigen::Matrix3Xd::Zero(3, k_count);
  for (int k = 0; k < k_count; ++k) {
    const Eigen::VectorXd q = plan.q.col(k), v = plan.v.col(k);
    momentum.col(k) = multibody::CentroidalMomentum(model, data, q, v);  // runs the FK
    com.col(k) = data.com;
    multibody::UpdateFramePlacements(model, data);
    for (int foot = 0; foot < plan.num_feet(); ++foot) {
      Eigen::Vector3d point = data.oMf[frames[foot]].translation();
      point.z() -= contacts.depth;
      contact_moment.col(k) +=
          (point - com.col(k)).cross(plan.contact_forces.col(k).segment<3>(3 * foot));
    }
  }
  const auto in_flight = [&](int k) { return plan.contact_forces.col(k).isZero(0.0); };

  PlanPhysics out;
  for (int k = 0; k < k_count;) {
    if (!in_flight(k)) {
      ++k;
      continue;
    }
    FlightPhysics f;
    f.first_knot = k;
    while (k + 1 < k_count && in_flight(k + 1)) ++k;
    f.last_knot = k;
    ++k;
    const int inner = f.last_knot - f.first_knot - 1;  // knots strictly inside the flight
    if (inner < 3) continue;
    // c(t) = c0 + v0 t + ½ a t², per axis, by least squares over the inner knots.
    Eigen::MatrixXd basis(inner, 3);
    Eigen::MatrixXd values(inner, 3);
    for (int i = 0; i < inner; ++i) {
      const double t = (i + 1) * plan.dt;
      basis.row(i) << 1.0, t, 0.5 * t * t;
      values.row(i) = com.col(f.first_knot + 1 + i).transpose();
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(basis);
    const Eigen::MatrixXd fit = qr.solve(values);
    f.com_acceleration = fit.row(2).transpose();
    f.com_fit_residual_m = std::sqrt((basis * fit - values).squaredNorm() / inner);
    f.vertical_error = std::abs(f.com_acceleration.z() / gravity.z() - 1.0);
    f.horizontal_acceleration = f.com_acceleration.head<2>().norm();
    const Eigen::Matrix3Xd angular =
        momentum.block(3, f.first_knot, 3, f.last_knot - f.first_knot + 1);
    f.angular_momentum = angular.rowwise().mean();
    const double scale = std::max(f.angular_momentum.norm(), kAngularMomentumFloor);
    f.angular_momentum_drift =
        (angular.colwise() - f.angular_momentum).colwise().norm().maxCoeff() / scale;
    out.max_vertical_error = std::max(out.max_vertical_error, f.vertical_error);
    out.max_horizontal_acceleration =
        std::max(out.max_horizontal_acceleration, f.horizontal_acceleration);
    out.max_angular_momentum_drift =
        std::max(out.max_angular_momentum_drift, f.angular_momentum_drift);
    out.flights.push_back(f);
  }
  // Stance intervals: m Δv_com / dt against the plan's forces and gravity, and ΔL against the
  // forces' moments, accumulated over each stance.
  const double weight = mass * gravity.norm();
  const double angular_scale =
      std::max(momentum.bottomRows<3>().colwise().norm().maxCoeff(), kAngularMomentumFloor);
  Eigen::Vector3d angular_error = Eigen::Vector3d::Zero();
  for (int k = 0; k + 1 < k_count; ++k) {
    if (in_flight(k)) {
      angular_error.setZero();
      continue;
    }
    Eigen::Vector3d force = mass * gravity;
    for (int foot = 0; foot < plan.num_feet(); ++foot) {
      force += plan.contact_forces.col(k).segment<3>(3 * foot);
    }
    const Eigen::Vector3d rate =
        (momentum.col(k + 1).head<3>() - momentum.col(k).head<3>()) / plan.dt;
    out.max_stance_force_error =
        std::max(out.max_stance_force_error, (rate - force).norm() / weight);
    angular_error +=
        momentum.col(k + 1).tail<3>() - momentum.col(k).tail<3>() - plan.dt * contact_moment.col(k);
    out.max_stance_angular_error =
        std::max(out.max_stance_angular_error, angular_error.norm() / angular_scale);
  }
  out.ok = out.max_vertical_error <= bounds.vertical_error &&
           out.max_horizontal_acceleration <= bounds.horizontal_acceleration &&
           out.max_angular_momentum_drift <= bounds.angular_momentum_drift &&
           out.max_stance_force_error <= bounds.stance_force_error &&
           out.max_stance_angular_error <= bounds.stance_angular_error;
  return out;
}

}  // namespace caper::opt
