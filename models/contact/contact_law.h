#pragma once

#include <cmath>

#include <Eigen/Core>

#include "models/contact/contact_parameters.h"

namespace caper::contact {

// Compliant point contact. Conventions: n is the terrain's outward unit normal, the penetration
// δ = -signed distance (m, > 0 when overlapping), its rate δ̇ = -v·n (m/s, > 0 when moving
// into the terrain), v the velocity of the body's contact point (the terrain is static). The
// returned forces act on the body. None of these functions allocates; they do not validate the
// parameters (call ContactParameters::Validate once when setting them).

// Hunt-Crossley normal force, N:
//   f_n = max(0, k·δ^(3/2)·(1 + d·δ̇))  for δ > 0,   f_n = 0 for δ <= 0.
// Continuous in δ (the damping vanishes with the elastic force at first touch, so there is no jump
// at impact) and never attractive: when the contact separates faster than 1/d it is cut to 0.
inline double HuntCrossleyNormalForce(double penetration, double penetration_rate, double stiffness,
                                      double dissipation) {
  if (!(penetration > 0.0)) return 0.0;
  const double elastic = stiffness * penetration * std::sqrt(penetration);
  const double force = elastic * (1.0 + dissipation * penetration_rate);
  return force > 0.0 ? force : 0.0;
}

// Regularized Coulomb friction, N:
//   f_t = -μ·f_n·v_t / sqrt(|v_t|² + v_ε²),
// with v_t the tangential slip velocity. Smooth; opposes v_t; |f_t| < μ·f_n and tends to μ·f_n for
// |v_t| >> v_ε; behaves as the damper -μ·f_n·v_t/v_ε for |v_t| << v_ε. Zero at v_t = 0, so a body
// held by friction creeps (see CreepSpeed).
inline Eigen::Vector3d RegularizedFrictionForce(const Eigen::Vector3d& tangential_velocity,
                                                double normal_force, double friction_coefficient,
                                                double slip_velocity) {
  const double scale = friction_coefficient * normal_force /
                       std::sqrt(tangential_velocity.squaredNorm() + slip_velocity * slip_velocity);
  return -scale * tangential_velocity;
}

// Total contact force on the body, f_n·n + f_t, for a contact point at `signed_distance` (m) from
// the terrain with outward unit `normal`, moving with `velocity` (m/s). Zero when not touching.
inline Eigen::Vector3d ComputeContactForce(const ContactParameters& parameters,
                                           double signed_distance, const Eigen::Vector3d& normal,
                                           const Eigen::Vector3d& velocity) {
  if (!(signed_distance < 0.0)) return Eigen::Vector3d::Zero();
  const double normal_velocity = velocity.dot(normal);
  const double normal_force = HuntCrossleyNormalForce(-signed_distance, -normal_velocity,
                                                      parameters.stiffness, parameters.dissipation);
  const Eigen::Vector3d tangential_velocity = velocity - normal_velocity * normal;
  return normal_force * normal + RegularizedFrictionForce(tangential_velocity, normal_force,
                                                          parameters.friction_coefficient,
                                                          parameters.slip_velocity);
}

// Penetration at rest under a normal load `weight` (N): δ0 = (weight/k)^(2/3), m.
// Throws std::invalid_argument unless weight >= 0 and stiffness > 0.
double StaticPenetration(double weight, double stiffness);

// Steady creep speed (m/s) of a block resting on a slope of angle `slope_angle` (rad, in
// [0, π/2)) under the regularized friction law. Along the slope the force balance at constant
// speed v is
//   μ·m·g·cos α · v / sqrt(v² + v_ε²) = m·g·sin α.
// With s = tan α / μ (the fraction of the friction cone used), v/sqrt(v² + v_ε²) = s gives
//   v = v_ε · s / sqrt(1 - s²)        for s < 1,
// independent of mass and of the normal law. For s >= 1 (beyond the friction angle) there is no
// steady state and the block accelerates: returns +infinity. The same formula gives the creep of a
// foot carrying a tangential load s·μ·f_n on flat ground.
// Throws std::invalid_argument unless mu > 0, v_eps > 0 and 0 <= slope_angle < π/2.
double CreepSpeed(double mu, double slope_angle, double v_eps);

}  // namespace caper::contact
