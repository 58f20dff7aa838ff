#pragma once

// Jump tasks built in code for the SRB timing tests, and the checks they share.

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "framework/math/so3.h"
#include "models/srb/srb_integrator.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"

namespace caper::opt::testing {

inline ContactPhase Phase(std::string name, std::vector<std::string> feet, int knots, double lo,
                          double hi, double init) {
  ContactPhase p;
  p.name = std::move(name);
  p.stance_feet = std::move(feet);
  p.knots = knots;
  p.min_duration = lo;
  p.max_duration = hi;
  p.initial_duration = init;
  return p;
}

/// 30 cm to the left, on flat ground: four legs, then flight.
inline JumpTask LateralJump() {
  JumpTask task;
  task.name = "lateral_jump_test";
  task.start_position = Eigen::Vector3d(0.0, 0.0, 0.2);
  task.target_position = Eigen::Vector3d(0.0, 0.3, 0.2);
  task.phases = {Phase("four_legs", {"FR", "FL", "RR", "RL"}, 25, 0.2, 0.8, 0.5),
                 Phase("flight", {}, 15, 0.1, 0.5, 0.3)};
  task.min_total_time = 0.3;
  task.max_total_time = 1.5;
  return task;
}

/// A roll of `turns` full turns about the body x axis off a 0.4 m box, landing on the ground:
/// four legs, the right legs, flight.
inline JumpTask BarrelRoll(double turns = 1.0, double box = 0.4) {
  JumpTask task;
  task.name = turns > 1.5 ? "double_barrel_roll_test" : "barrel_roll_test";
  Platform platform;
  platform.name = "box";
  platform.center = Eigen::Vector3d(0.0, 0.0, box / 2);
  platform.size = Eigen::Vector3d(0.8, 0.6, box);
  task.platforms.push_back(platform);
  task.start_position = Eigen::Vector3d(0.0, 0.0, box + 0.2);
  task.target_position = Eigen::Vector3d(0.0, -0.6, 0.2);
  task.target_rotation_vector = Eigen::Vector3d(2.0 * std::numbers::pi * turns, 0.0, 0.0);
  task.phases = {Phase("four_legs", {"FR", "FL", "RR", "RL"}, 25, 0.2, 0.8, 0.5),
                 Phase("right_legs", {"FR", "RR"}, 15, 0.1, 0.5, 0.3),
                 Phase("flight", {}, 25 * static_cast<int>(turns), 0.2, 1.0, 0.35 * turns + 0.1)};
  task.min_total_time = 0.5;
  task.max_total_time = 2.5;
  return task;
}

/// Re-integrates (1a)-(1c) from the plan's first knot with each interval's forces held at their
/// contact points, by RK4 (srb::IntegrateSrbStep) at steps of at most `step` s.
inline srb::SrbState Reintegrate(const SrbKnotTrajectory& knots, const srb::SrbModel<double>& model,
                                 double step = 1e-4) {
  srb::SrbState state;
  state.position = knots.position.col(0);
  state.velocity = knots.velocity.col(0);
  state.rotation = knots.rotation[0];
  state.angular_velocity = knots.angular_velocity.col(0);
  for (int k = 0; k < knots.num_intervals(); ++k) {
    const double dt = knots.times[k + 1] - knots.times[k];
    const int n = std::max(1, static_cast<int>(std::ceil(dt / step - 1e-9)));
    for (int i = 0; i < n; ++i) {
      state =
          srb::IntegrateSrbStep(model, state, knots.forces[k], knots.contact_positions[k], dt / n);
    }
  }
  return state;
}

/// ∫ Ω dt over the knots by the trapezoid rule, in body axes.
inline Eigen::Vector3d IntegratedAngularVelocity(const SrbKnotTrajectory& knots) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int k = 0; k < knots.num_intervals(); ++k) {
    total += 0.5 * (knots.times[k + 1] - knots.times[k]) *
             (knots.angular_velocity.col(k) + knots.angular_velocity.col(k + 1));
  }
  return total;
}

}  // namespace caper::opt::testing
