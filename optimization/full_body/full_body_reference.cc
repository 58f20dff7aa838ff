#include "optimization/full_body/full_body_reference.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "framework/math/so3.h"

namespace caper::opt {

FullBodyReference FullBodyReference::FromSrbPlan(const SrbPlan& plan, double foot_radius) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("FullBodyReference::FromSrbPlan: task '" + plan.task_name +
                                "': " + what);
  };
  if (!plan.ok()) fail("the SRB plan did not solve (" + plan.report.backend_status + ")");
  if (plan.num_samples() < 2) fail("the SRB plan has fewer than 2 samples");
  FullBodyReference ref;
  ref.feet = plan.feet;
  ref.durations = plan.durations;
  for (const std::vector<std::string>& names : plan.stance_feet) {
    std::vector<int>& stance = ref.stance.emplace_back();
    for (const std::string& name : names) {
      const auto it = std::find(plan.feet.begin(), plan.feet.end(), name);
      if (it == plan.feet.end()) fail("stance foot '" + name + "' is not one of the plan's feet");
      stance.push_back(static_cast<int>(it - plan.feet.begin()));
    }
  }
  ref.times = plan.times;
  ref.com = plan.position;
  ref.rotation = plan.rotation;
  ref.contact_points = plan.foot_positions.front();
  ref.contact_points.row(2).array() -= foot_radius;
  ref.forces = plan.forces;
  return ref;
}

double FullBodyReference::total_time() const {
  return std::accumulate(durations.begin(), durations.end(), 0.0);
}

void FullBodyReference::Sample(double t, Eigen::Vector3d& com_out,
                               Eigen::Matrix3d& rotation_out) const {
  if (times.size() < 2) throw std::logic_error("FullBodyReference: fewer than 2 samples");
  t = std::clamp(t, times.front(), times.back());
  auto it = std::upper_bound(times.begin(), times.end(), t);
  int i = static_cast<int>(it - times.begin()) - 1;
  i = std::clamp(i, 0, static_cast<int>(times.size()) - 2);
  const double span = times[i + 1] - times[i];
  const double s = span > 0.0 ? (t - times[i]) / span : 0.0;
  com_out = (1.0 - s) * com.col(i) + s * com.col(i + 1);
  const Eigen::Vector3d step =
      math::Log(Eigen::Matrix3d(rotation[i].transpose() * rotation[i + 1]));
  rotation_out = rotation[i] * math::Exp(Eigen::Vector3d(s * step));
}

const Eigen::Matrix3Xd& FullBodyReference::SampleForces(double t) const {
  if (forces.empty()) throw std::logic_error("FullBodyReference: no foot forces");
  if (times.empty()) throw std::logic_error("FullBodyReference: no samples");
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const int i =
      std::clamp(static_cast<int>(it - times.begin()) - 1, 0, static_cast<int>(forces.size()) - 1);
  return forces[i];
}

void FullBodyReference::Validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("FullBodyReference: " + what);
  };
  if (durations.empty() || durations.size() != stance.size()) {
    fail("durations and stance need one entry per phase");
  }
  for (const double d : durations) {
    if (!(d > 0.0)) fail("phase durations must be positive");
  }
  for (const auto& feet_in_phase : stance) {
    for (const int f : feet_in_phase) {
      if (f < 0 || f >= static_cast<int>(feet.size())) fail("stance foot index out of range");
    }
  }
  const auto n = static_cast<Eigen::Index>(times.size());
  if (n < 2 || com.cols() != n || static_cast<Eigen::Index>(rotation.size()) != n) {
    fail("times, com and rotation need the same number (>= 2) of samples");
  }
  for (Eigen::Index i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) fail("sample times must increase");
  }
  if (contact_points.cols() != static_cast<Eigen::Index>(feet.size())) {
    fail("contact_points needs one column per foot");
  }
  if (!forces.empty()) {
    if (static_cast<Eigen::Index>(forces.size()) != n) {
      fail("forces needs one entry per sample (or none)");
    }
    for (const Eigen::Matrix3Xd& f : forces) {
      if (f.cols() != static_cast<Eigen::Index>(feet.size())) {
        fail("forces needs one column per foot");
      }
    }
  }
}

}  // namespace caper::opt
