#include "framework/simulator/integrator.h"

#include <cmath>
#include <stdexcept>

namespace caper {

Integrator::Integrator(IntegratorSettings settings) : settings_(settings) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(settings_.relative_tolerance) || !positive(settings_.absolute_tolerance)) {
    throw std::invalid_argument("Integrator: tolerances must be positive (relative " +
                                std::to_string(settings_.relative_tolerance) + ", absolute " +
                                std::to_string(settings_.absolute_tolerance) + ")");
  }
  if (!non_negative(settings_.max_step) || !non_negative(settings_.fixed_step)) {
    throw std::invalid_argument("Integrator: max_step and fixed_step must be >= 0");
  }
  if (settings_.max_steps_per_call <= 0) {
    throw std::invalid_argument("Integrator: max_steps_per_call must be positive");
  }
}

void Integrator::Initialize(Derivatives f, double t0, const Eigen::VectorXd& x0) {
  f_ = std::move(f);
  t_ = t0;
  DoInitialize(t0, x0);
  initialized_ = true;
}

void Integrator::Reinitialize(double t, const Eigen::VectorXd& x) {
  if (!initialized_) throw std::logic_error(name() + ": Reinitialize before Initialize");
  t_ = t;
  ++statistics_.reinitializations;
  DoReinitialize(t, x);
}

void Integrator::IntegrateTo(double t_stop, Eigen::VectorXd* x) {
  if (!initialized_) throw std::logic_error(name() + ": IntegrateTo before Initialize");
  if (t_stop < t_) {
    throw std::invalid_argument(name() + ": cannot integrate backwards from t = " +
                                std::to_string(t_) + " to " + std::to_string(t_stop));
  }
  if (t_stop == t_) return;
  DoIntegrateTo(t_stop, x);
  t_ = t_stop;
}

const IntegratorStatistics& Integrator::statistics() const {
  statistics_.steps = DoCountSteps();
  return statistics_;
}

}  // namespace caper
