#pragma once

#include <memory>

#include "framework/simulator/integrator.h"

namespace caper {

namespace internal {
class SundialsWorkspace;
}

/// SUNDIALS ARKODE's one-step Runge-Kutta methods: adaptive explicit (ERKStep; Dormand-Prince 5(4)
/// by default) or diagonally implicit for stiff systems (ARKStep; by default the stiffly accurate,
/// L-stable 4th-order ARK4(3)6L[2]SA DIRK, which on Robertson's problem takes a third of the steps
/// of SDIRK 5-3-4; Newton iterations with a dense linear solver and a difference-quotient
/// Jacobian).
/// Error-controlled with the settings' tolerances, or fixed-step when settings.fixed_step > 0.
///
/// A one-step method carries nothing across steps but the step size and the derivative at the
/// step's start; Reinitialize (ERKStepReset/ARKStepReset) discards only that, so an input that
/// changes at every 10 kHz tick costs about one extra derivative evaluation per tick.
class ArkodeIntegrator final : public Integrator {
 public:
  enum class Method { kExplicit, kDiagonallyImplicit };
  static constexpr int kClassicalRk4 = -2;

  /// `butcher_table`: an ARKODE table ID (ARKODE_ERKTableID or ARKODE_DIRKTableID), -1 for the
  /// default of `method`, or kClassicalRk4 (explicit only): Kutta's 4-stage 4th-order method,
  /// which ARKODE does not ship as a table.
  explicit ArkodeIntegrator(IntegratorSettings settings = {}, Method method = Method::kExplicit,
                            int butcher_table = -1);
  ~ArkodeIntegrator() override;
  std::string name() const override;

 private:
  void DoInitialize(double t0, const Eigen::VectorXd& x0) override;
  void DoReinitialize(double t, const Eigen::VectorXd& x) override;
  void DoIntegrateTo(double t_stop, Eigen::VectorXd* x) override;
  long DoCountSteps() const override;
  void Free();

  Method method_;
  int butcher_table_;
  std::unique_ptr<internal::SundialsWorkspace> workspace_;
  void* memory_ = nullptr;
};

}  // namespace caper
