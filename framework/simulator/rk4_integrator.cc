#include "framework/simulator/rk4_integrator.h"

#include <cmath>
#include <stdexcept>

namespace caper {

Rk4Integrator::Rk4Integrator(IntegratorSettings settings) : Integrator(settings) {
  if (!(settings_.fixed_step > 0.0)) {
    throw std::invalid_argument("RK4: settings.fixed_step must be positive (it is " +
                                std::to_string(settings_.fixed_step) + ")");
  }
}

void Rk4Integrator::DoInitialize(double, const Eigen::VectorXd& x0) {
  const auto n = x0.size();
  x_ = x0;
  k1_.resize(n);
  k2_.resize(n);
  k3_.resize(n);
  k4_.resize(n);
  tmp_.resize(n);
}

void Rk4Integrator::DoIntegrateTo(double t_stop, Eigen::VectorXd* x) {
  x_ = *x;
  const double t0 = time();
  const double span = t_stop - t0;
  // The fewest equal steps of at most fixed_step; the 1e-9 keeps 1e-3 / 1e-4 from becoming 11.
  const long n = std::max(1L, static_cast<long>(std::ceil(span / settings_.fixed_step - 1e-9)));
  const double h = span / static_cast<double>(n);
  for (long i = 0; i < n; ++i) {
    const double t = t0 + span * static_cast<double>(i) / static_cast<double>(n);
    EvalDerivatives(t, x_, k1_);
    tmp_ = x_ + 0.5 * h * k1_;
    EvalDerivatives(t + 0.5 * h, tmp_, k2_);
    tmp_ = x_ + 0.5 * h * k2_;
    EvalDerivatives(t + 0.5 * h, tmp_, k3_);
    tmp_ = x_ + h * k3_;
    EvalDerivatives(t + h, tmp_, k4_);
    x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    ++steps_;
  }
  *x = x_;
}

}  // namespace caper
