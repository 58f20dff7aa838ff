#pragma once

#include <memory>

#include "framework/simulator/integrator.h"

struct ARKodeButcherTableMem;  // SUNDIALS' ARKodeButcherTable

namespace caper {

namespace internal {
class SundialsWorkspace;
}

/// SUNDIALS ARKODE's one-step Runge-Kutta methods: explicit (Dormand-Prince 5(4) by default) or
/// diagonally implicit for stiff systems (by default the stiffly accurate, L-stable 4th-order
/// ARK4(3)6L[2]SA DIRK, which on Robertson's problem takes a third of the steps of SDIRK 5-3-4;
/// Newton iterations with a dense linear solver and a difference-quotient Jacobian).
/// Error-controlled with the settings' tolerances, or fixed-step when settings.fixed_step > 0.
///
/// Steppers. An error-controlled explicit method runs on ERKStep, which reuses the derivative at
/// the end of a step as the next step's first stage; Reinitialize (ERKStepReset) discards it, so
/// an input that changes at every 10 kHz tick costs one extra evaluation per tick. A fixed-step
/// explicit method runs on ARKStep with the explicit table only and the Lagrange interpolant: it
/// evaluates every stage afresh and nothing at a step's end (SUNDIALS 6.4's ERKStep evaluates f
/// there for its Hermite interpolant whatever the table), so a step costs exactly its stages and
/// Reinitialize with the state unchanged (an event changed only f, e.g. a new torque) restarts
/// nothing. The diagonally implicit methods run on ARKStep.
class ArkodeIntegrator final : public Integrator {
 public:
  enum class Method { kExplicit, kDiagonallyImplicit };
  static constexpr int kClassicalRk4 = -2;
  static constexpr int kRalston = -3;

  /// `butcher_table`: an ARKODE table ID (ARKODE_ERKTableID or ARKODE_DIRKTableID), -1 for the
  /// default of `method`, or one of the explicit tables ARKODE does not ship: kClassicalRk4
  /// (Kutta's 4th-order method), kRalston (the 2-stage 2nd-order method of least error bound).
  ///
  /// With error control, SUNDIALS before 6.6 takes an explicit method whose last node is c_s = 1
  /// for first-same-as-last and reuses its last stage as the next step's first, which is wrong
  /// unless the table's last row of A is b (LLNL/sundials issue 311): Heun-Euler, the ARK* explicit
  /// tables, and the classical RK4 written as 4 stages would all silently lose an order between
  /// resets. So there kClassicalRk4 is written with a fifth stage at y_{n+1} that makes it truly
  /// first-same-as-last, and a table ID with the flaw throws std::invalid_argument on such a
  /// SUNDIALS (from the first Initialize). Fixed-step, on ARKStep, RK4 has its four stages.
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
  bool uses_erkstep() const;
  /// The explicit table (the caller frees it); throws std::invalid_argument (see the constructor).
  ::ARKodeButcherTableMem* ExplicitTable() const;

  Method method_;
  int butcher_table_;
  bool fresh_stages_;  // fixed-step explicit: ARKStep, every stage evaluated afresh

  std::unique_ptr<internal::SundialsWorkspace> workspace_;
  void* memory_ = nullptr;
};

}  // namespace caper
