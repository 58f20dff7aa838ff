#include "models/contact/contact_law.h"

#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace caper::contact {

void ContactParameters::Validate() const {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!(stiffness > 0.0) || !finite(stiffness)) {
    throw std::invalid_argument("ContactParameters: stiffness must be positive, got " +
                                std::to_string(stiffness));
  }
  if (!(dissipation >= 0.0) || !finite(dissipation)) {
    throw std::invalid_argument("ContactParameters: dissipation must be >= 0, got " +
                                std::to_string(dissipation));
  }
  if (!(friction_coefficient > 0.0) || !finite(friction_coefficient)) {
    throw std::invalid_argument("ContactParameters: friction_coefficient must be positive, got " +
                                std::to_string(friction_coefficient));
  }
  if (!(slip_velocity > 0.0) || !finite(slip_velocity)) {
    throw std::invalid_argument("ContactParameters: slip_velocity must be positive, got " +
                                std::to_string(slip_velocity));
  }
}

double StaticPenetration(double weight, double stiffness) {
  if (!(weight >= 0.0) || !std::isfinite(weight)) {
    throw std::invalid_argument("StaticPenetration: weight must be >= 0, got " +
                                std::to_string(weight));
  }
  if (!(stiffness > 0.0) || !std::isfinite(stiffness)) {
    throw std::invalid_argument("StaticPenetration: stiffness must be positive, got " +
                                std::to_string(stiffness));
  }
  return std::cbrt((weight / stiffness) * (weight / stiffness));
}

double CreepSpeed(double mu, double slope_angle, double v_eps) {
  if (!(mu > 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("CreepSpeed: mu must be positive, got " + std::to_string(mu));
  }
  if (!(v_eps > 0.0) || !std::isfinite(v_eps)) {
    throw std::invalid_argument("CreepSpeed: v_eps must be positive, got " + std::to_string(v_eps));
  }
  if (!(slope_angle >= 0.0) || !(slope_angle < std::numbers::pi / 2)) {
    throw std::invalid_argument("CreepSpeed: slope_angle must be in [0, pi/2), got " +
                                std::to_string(slope_angle));
  }
  const double s = std::tan(slope_angle) / mu;
  if (s >= 1.0) return std::numeric_limits<double>::infinity();
  return v_eps * s / std::sqrt((1.0 - s) * (1.0 + s));
}

}  // namespace caper::contact
