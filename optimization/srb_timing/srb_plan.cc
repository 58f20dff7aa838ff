#include "optimization/srb_timing/srb_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/math/so3.h"

namespace caper::opt {

namespace {

Eigen::Matrix3d Geodesic(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double sigma) {
  const Eigen::Vector3d step = math::RotationError(a, b);
  return a * math::Exp((sigma * step).eval());
}

// Index i with times[i] <= t < times[i + 1], clamped to [0, size - 2].
int IntervalAt(const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const int i = static_cast<int>(it - times.begin()) - 1;
  return std::clamp(i, 0, std::max(0, static_cast<int>(times.size()) - 2));
}

}  // namespace

double SrbPlan::total_time() const {
  double total = 0.0;
  for (double d : durations) total += d;
  return total;
}

int SrbPlan::PhaseAt(double t) const {
  int phase = 0;
  for (size_t i = 0; i < phase_start_times.size(); ++i) {
    if (t >= phase_start_times[i]) phase = static_cast<int>(i);
  }
  return phase;
}

bool SrbPlan::InContact(int phase, int foot) const {
  if (phase < 0 || phase >= static_cast<int>(stance_feet.size()) || foot < 0 ||
      foot >= static_cast<int>(feet.size())) {
    return false;
  }
  const auto& stance = stance_feet[phase];
  return std::find(stance.begin(), stance.end(), feet[foot]) != stance.end();
}

SrbSample SrbPlan::SampleAt(double t) const {
  if (times.empty()) throw std::logic_error("SrbPlan::SampleAt: the plan has no samples");
  t = std::clamp(t, times.front(), times.back());
  SrbSample s;
  s.time = t;
  s.phase = PhaseAt(t);
  if (times.size() == 1) {
    s.position = position.col(0);
    s.velocity = velocity.col(0);
    s.rotation = rotation[0];
    s.angular_velocity = angular_velocity.col(0);
    s.foot_positions = foot_positions[0];
    s.forces = forces[0];
    return s;
  }
  const int i = IntervalAt(times, t);
  const double span = times[i + 1] - times[i];
  const double sigma = span > 0.0 ? std::clamp((t - times[i]) / span, 0.0, 1.0) : 0.0;
  s.position = (1.0 - sigma) * position.col(i) + sigma * position.col(i + 1);
  s.velocity = (1.0 - sigma) * velocity.col(i) + sigma * velocity.col(i + 1);
  s.angular_velocity =
      (1.0 - sigma) * angular_velocity.col(i) + sigma * angular_velocity.col(i + 1);
  s.rotation = Geodesic(rotation[i], rotation[i + 1], sigma);
  s.foot_positions = (1.0 - sigma) * foot_positions[i] + sigma * foot_positions[i + 1];
  s.forces = sigma >= 1.0 ? forces[i + 1] : forces[i];
  return s;
}

void SrbPlan::Resample(const SrbKnotTrajectory& knots, double mass, const Eigen::Vector3d& gravity,
                       double sample_rate_hz, SrbPlan& plan) {
  if (knots.times.size() < 2 || knots.num_intervals() + 1 != static_cast<int>(knots.times.size())) {
    throw std::invalid_argument("SrbPlan::Resample: the knot trajectory is empty or inconsistent");
  }
  if (!(sample_rate_hz > 0.0)) {
    throw std::invalid_argument("SrbPlan::Resample: sample_rate_hz must be positive");
  }
  plan.sample_rate_hz = sample_rate_hz;
  const double total = knots.times.back();
  std::vector<double> t;
  for (int j = 0;; ++j) {
    const double tj = j / sample_rate_hz;
    if (tj >= total - 1e-9) break;
    t.push_back(tj);
  }
  t.push_back(total);
  const int m = static_cast<int>(t.size());
  const int feet = static_cast<int>(knots.feet.size());
  plan.times = t;
  plan.position.resize(3, m);
  plan.velocity.resize(3, m);
  plan.angular_velocity.resize(3, m);
  plan.rotation.assign(m, Eigen::Matrix3d::Identity());
  plan.foot_positions.assign(m, Eigen::Matrix3Xd::Zero(3, feet));
  plan.forces.assign(m, Eigen::Matrix3Xd::Zero(3, feet));
  for (int j = 0; j < m; ++j) {
    const int k = IntervalAt(knots.times, t[j]);
    const double dt = knots.times[k + 1] - knots.times[k];
    const double tau = std::clamp(t[j] - knots.times[k], 0.0, dt);
    const double sigma = dt > 0.0 ? tau / dt : 0.0;
    const Eigen::Vector3d a = knots.forces[k].rowwise().sum() / mass + gravity;
    plan.position.col(j) =
        knots.position.col(k) + tau * knots.velocity.col(k) + 0.5 * tau * tau * a;
    plan.velocity.col(j) = knots.velocity.col(k) + tau * a;
    plan.angular_velocity.col(j) =
        (1.0 - sigma) * knots.angular_velocity.col(k) + sigma * knots.angular_velocity.col(k + 1);
    plan.rotation[j] = Geodesic(knots.rotation[k], knots.rotation[k + 1], sigma);
    plan.foot_positions[j] =
        (1.0 - sigma) * knots.foot_positions[k] + sigma * knots.foot_positions[k + 1];
    // The last sample is the end of the last interval: its force is that interval's.
    plan.forces[j] = knots.forces[k];
  }
}

}  // namespace caper::opt
