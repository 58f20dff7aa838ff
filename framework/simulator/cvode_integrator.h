#pragma once

#include <memory>

#include "framework/simulator/integrator.h"

namespace caper {

namespace internal {
class SundialsWorkspace;
}

/// SUNDIALS CVODE's variable-order, variable-step multistep methods: BDF (stiff; Newton iterations
/// with a dense linear solver and a difference-quotient Jacobian) or Adams-Moulton (non-stiff;
/// fixed-point iterations). Error-controlled with the settings' tolerances; max_step honoured.
///
/// A multistep method builds its order from the history of past steps, so a discontinuity
/// (Reinitialize, CVodeReInit) restarts it at order 1 with a small step: it suits systems whose
/// inputs change rarely. CVODE has no fixed-step mode: settings.fixed_step > 0 throws.
class CvodeIntegrator final : public Integrator {
 public:
  enum class Method { kBdf, kAdams };

  explicit CvodeIntegrator(IntegratorSettings settings = {}, Method method = Method::kBdf);
  ~CvodeIntegrator() override;
  std::string name() const override {
    return method_ == Method::kBdf ? "CVODE BDF" : "CVODE Adams";
  }

 private:
  void DoInitialize(double t0, const Eigen::VectorXd& x0) override;
  void DoReinitialize(double t, const Eigen::VectorXd& x) override;
  void DoIntegrateTo(double t_stop, Eigen::VectorXd* x) override;
  long DoCountSteps() const override;
  long CurrentSteps() const;

  Method method_;
  std::unique_ptr<internal::SundialsWorkspace> workspace_;
  void* memory_ = nullptr;
  void* nonlinear_solver_ = nullptr;  // SUNNonlinearSolver for Adams
  long steps_before_reinit_ = 0;      // CVodeReInit zeroes CVODE's own counters
};

}  // namespace caper
