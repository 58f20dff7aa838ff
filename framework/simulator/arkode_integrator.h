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
/// (SUNDIALS 6.4 evaluates f at the end of every step and keeps it for the next, so the restart
/// is what makes the next step see the new input: it cannot be skipped.)
class ArkodeIntegrator final : public Integrator {
 public:
  enum class Method { kExplicit, kDiagonallyImplicit };
  static constexpr int kClassicalRk4 = -2;
  static constexpr int kRalston = -3;

  /// `butcher_table`: an ARKODE table ID (ARKODE_ERKTableID or ARKODE_DIRKTableID), -1 for the
  /// default of `method`, or one of the explicit tables ARKODE does not ship: kClassicalRk4
  /// (Kutta's 4th-order method), kRalston (the 2-stage 2nd-order method of least error bound).
  ///
  /// SUNDIALS before 6.6 takes an explicit method whose last node is c_s = 1 for
  /// first-same-as-last and reuses its last stage as the next step's first, which is wrong unless
  /// the table's last row of A is b (LLNL/sundials issue 311): Heun-Euler, the ARK* explicit
  /// tables, and the classical RK4 written as 4 stages would all silently lose an order between
  /// resets. So kClassicalRk4 is written with a fifth stage at y_{n+1} that makes it truly
  /// first-same-as-last, and a table ID with the flaw throws std::invalid_argument on such a
  /// SUNDIALS (from the first Initialize).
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
