// The fixed-step ARKODE tables the plant uses (systems/plant/plant_integrator.h), and the plain
// RK4 they stand beside, have the order they claim: on the harmonic oscillator x'' = −x (exact
// solution cos t), halving the step divides the error at t = 2 by about 2^order.

#include <cmath>
#include <memory>

#include <arkode/arkode_butcher_erk.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sundials/sundials_config.h>

#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/rk4_integrator.h"

namespace caper {
namespace {

double OscillatorError(Integrator* integrator) {
  integrator->Initialize([](double, const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> xdot) { xdot << x[1], -x[0]; },
                         0.0, Eigen::Vector2d(1.0, 0.0));
  Eigen::VectorXd x = Eigen::Vector2d(1.0, 0.0);  // in: the state at the current time
  integrator->IntegrateTo(2.0, &x);
  return std::hypot(x[0] - std::cos(2.0), x[1] + std::sin(2.0));
}

template <typename Make>
double ObservedOrder(Make make) {
  IntegratorSettings coarse, fine;
  coarse.fixed_step = 0.02;
  fine.fixed_step = 0.01;
  const std::unique_ptr<Integrator> a = make(coarse), b = make(fine);
  return std::log2(OscillatorError(a.get()) / OscillatorError(b.get()));
}

TEST(FixedStepOrder, RalstonIsSecondOrderKnothWolkeThirdAndBothRk4sFourth) {
  const auto arkode = [](int table) {
    return [table](IntegratorSettings s) {
      return std::make_unique<ArkodeIntegrator>(s, ArkodeIntegrator::Method::kExplicit, table);
    };
  };
  EXPECT_NEAR(ObservedOrder(arkode(ArkodeIntegrator::kRalston)), 2.0, 0.1);
  EXPECT_NEAR(ObservedOrder(arkode(ARKODE_KNOTH_WOLKE_3_3)), 3.0, 0.1);
  EXPECT_NEAR(ObservedOrder(arkode(ArkodeIntegrator::kClassicalRk4)), 4.0, 0.1);
  EXPECT_NEAR(
      ObservedOrder([](IntegratorSettings s) { return std::make_unique<Rk4Integrator>(s); }), 4.0,
      0.1);
  // ARKODE's classical RK4 is the same method as the plain one.
  IntegratorSettings s;
  s.fixed_step = 0.01;
  ArkodeIntegrator arkode_rk4(s, ArkodeIntegrator::Method::kExplicit,
                              ArkodeIntegrator::kClassicalRk4);
  Rk4Integrator rk4(s);
  EXPECT_NEAR(OscillatorError(&arkode_rk4), OscillatorError(&rk4), 1e-12);
  // Four evaluations a step, and one to start.
  EXPECT_EQ(arkode_rk4.statistics().derivative_evaluations, 4 * 200 + 1);
}

// A restart after the derivative function changed (an input stepped, the state did not): every
// method must integrate the new function from the restart on. ẋ = u with u = 1 on [0, 1] and
// u = 2 after: x(2) = 3 exactly for any Runge-Kutta method (a fixed-step method restarts nothing:
// it evaluates f afresh at every step's start anyway).
TEST(FixedStepOrder, ARestartAfterAnInputStepIntegratesTheNewInput) {
  for (const int table : {ArkodeIntegrator::kRalston, ArkodeIntegrator::kClassicalRk4,
                          static_cast<int>(ARKODE_KNOTH_WOLKE_3_3)}) {
    SCOPED_TRACE(table);
    IntegratorSettings s;
    s.fixed_step = 0.1;
    ArkodeIntegrator integrator(s, ArkodeIntegrator::Method::kExplicit, table);
    double u = 1.0;
    integrator.Initialize([&u](double, const Eigen::Ref<const Eigen::VectorXd>&,
                               Eigen::Ref<Eigen::VectorXd> xdot) { xdot[0] = u; },
                          0.0, Eigen::VectorXd::Zero(1));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    for (int k = 1; k <= 10; ++k) integrator.IntegrateTo(0.1 * k, &x);
    EXPECT_NEAR(x[0], 1.0, 1e-12);
    u = 2.0;
    integrator.Reinitialize(1.0, x);
    for (int k = 11; k <= 20; ++k) integrator.IntegrateTo(0.1 * k, &x);
    EXPECT_NEAR(x[0], 3.0, 1e-12);
  }
}

// An explicit table with c_s = 1 that is not first-same-as-last: with error control (ERKStep) the
// SUNDIALS of Debian 12 would reuse its last stage wrongly (LLNL/sundials issue 311), so it is
// refused with the reason; at a fixed step (ARKStep, every stage evaluated afresh) it keeps its
// order.
TEST(FixedStepOrder, ATableSundialsWouldMistakeForFsalIsRefusedWithErrorControlOnly) {
  ArkodeIntegrator adaptive({}, ArkodeIntegrator::Method::kExplicit, ARKODE_HEUN_EULER_2_1_2);
#if SUNDIALS_VERSION_MAJOR == 6 && SUNDIALS_VERSION_MINOR < 6
  EXPECT_THAT([&] { OscillatorError(&adaptive); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("LLNL/sundials issue 311")));
#else
  EXPECT_NO_THROW(OscillatorError(&adaptive));
#endif
  EXPECT_NEAR(ObservedOrder([](IntegratorSettings s) {
                return std::make_unique<ArkodeIntegrator>(s, ArkodeIntegrator::Method::kExplicit,
                                                          ARKODE_HEUN_EULER_2_1_2);
              }),
              2.0, 0.1);
}

// A fixed-step explicit step costs exactly its stages, and a restart with the state unchanged
// (only the derivative function changed) costs nothing.
TEST(FixedStepOrder, AFixedStepCostsItsStagesAndAnInputChangeNoRestart) {
  IntegratorSettings s;
  s.fixed_step = 0.1;
  ArkodeIntegrator ralston(s, ArkodeIntegrator::Method::kExplicit, ArkodeIntegrator::kRalston);
  ralston.Initialize([](double, const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> xdot) { xdot = -x; },
                     0.0, Eigen::VectorXd::Ones(1));
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  for (int k = 1; k <= 10; ++k) {
    ralston.IntegrateTo(0.1 * k, &x);
    ralston.Reinitialize(0.1 * k, x);
  }
  EXPECT_EQ(ralston.statistics().derivative_evaluations, 1 + 2 * 10);
  // A changed state does restart (one evaluation at the new state).
  x[0] = 2.0;
  ralston.Reinitialize(1.0, x);
  ralston.IntegrateTo(1.1, &x);
  EXPECT_EQ(ralston.statistics().derivative_evaluations, 1 + 2 * 10 + 1 + 2);
}

}  // namespace
}  // namespace caper
