#pragma once

#include "framework/simulator/integrator.h"

namespace caper {

/// The classic fixed-step fourth-order Runge-Kutta method, for reference. Each interval between
/// events is split into the fewest equal steps no longer than `settings.fixed_step` (required).
/// Tolerances and max_step are not used. No heap allocation after Initialize.
class Rk4Integrator final : public Integrator {
 public:
  explicit Rk4Integrator(IntegratorSettings settings);
  std::string name() const override { return "RK4"; }

 private:
  void DoInitialize(double t0, const Eigen::VectorXd& x0) override;
  void DoReinitialize(double, const Eigen::VectorXd&) override {}
  void DoIntegrateTo(double t_stop, Eigen::VectorXd* x) override;
  long DoCountSteps() const override { return steps_; }

  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, tmp_;
  long steps_ = 0;
};

}  // namespace caper
