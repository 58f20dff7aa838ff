#include "models/srb/srb_integrator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/math/so3.h"
#include "models/srb/srb_dynamics.h"

namespace caper::srb {
namespace {

// Time derivative of (θ, p, v, Ω) in the local exponential chart around R_k.
struct LocalRates {
  Eigen::Vector3d theta;
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
  Eigen::Vector3d angular_velocity;
};

struct LocalState {
  Eigen::Vector3d theta;
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
  Eigen::Vector3d angular_velocity;

  LocalState Plus(const LocalRates& rates, double h) const {
    return {theta + h * rates.theta, position + h * rates.position, velocity + h * rates.velocity,
            angular_velocity + h * rates.angular_velocity};
  }
};

LocalRates Rates(const SrbModel<double>& model, const Eigen::Matrix3d& base_rotation,
                 const LocalState& x, const Eigen::Ref<const Eigen::Matrix3Xd>& forces,
                 const Eigen::Ref<const Eigen::Matrix3Xd>& foot_positions) {
  const Eigen::Matrix3d rotation = base_rotation * math::Exp(x.theta);
  const SrbAcceleration<double> acc = ComputeSrbAcceleration(model, rotation, x.angular_velocity,
                                                             x.position, forces, foot_positions);
  const Eigen::Vector3d& w = x.angular_velocity;
  const Eigen::Vector3d theta_cross_w = x.theta.cross(w);
  return {w + 0.5 * theta_cross_w + x.theta.cross(theta_cross_w) / 12.0, x.velocity, acc.linear,
          acc.angular};
}

}  // namespace

SrbState IntegrateSrbStep(const SrbModel<double>& model, const SrbState& state,
                          const Eigen::Ref<const Eigen::Matrix3Xd>& forces,
                          const Eigen::Ref<const Eigen::Matrix3Xd>& foot_positions, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("IntegrateSrbStep: dt must be positive and finite, got " +
                                std::to_string(dt));
  }
  if (forces.cols() != foot_positions.cols()) {
    throw std::invalid_argument("IntegrateSrbStep: forces has " + std::to_string(forces.cols()) +
                                " columns but foot_positions has " +
                                std::to_string(foot_positions.cols()));
  }
  const LocalState x0{Eigen::Vector3d::Zero(), state.position, state.velocity,
                      state.angular_velocity};
  const Eigen::Matrix3d& r0 = state.rotation;
  const LocalRates k1 = Rates(model, r0, x0, forces, foot_positions);
  const LocalRates k2 = Rates(model, r0, x0.Plus(k1, 0.5 * dt), forces, foot_positions);
  const LocalRates k3 = Rates(model, r0, x0.Plus(k2, 0.5 * dt), forces, foot_positions);
  const LocalRates k4 = Rates(model, r0, x0.Plus(k3, dt), forces, foot_positions);
  const double w = dt / 6.0;
  SrbState next;
  const Eigen::Vector3d theta = w * (k1.theta + 2.0 * k2.theta + 2.0 * k3.theta + k4.theta);
  next.rotation = r0 * math::Exp(theta);
  next.position =
      state.position + w * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  next.velocity =
      state.velocity + w * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  next.angular_velocity =
      state.angular_velocity + w * (k1.angular_velocity + 2.0 * k2.angular_velocity +
                                    2.0 * k3.angular_velocity + k4.angular_velocity);
  return next;
}

}  // namespace caper::srb
