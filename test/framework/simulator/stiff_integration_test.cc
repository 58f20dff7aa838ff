// Robertson's chemical kinetics, the classic stiff problem: the implicit methods reach the
// reference solution in far fewer steps than an explicit method at the same tolerance.

#include <gtest/gtest.h>

#include "framework/core/leaf_system.h"
#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/cvode_integrator.h"
#include "framework/simulator/simulator.h"

namespace caper {
namespace {

class Robertson final : public LeafSystem {
 public:
  Robertson() { DeclareContinuousState(Eigen::Vector3d(1.0, 0.0, 0.0)); }

 private:
  void DoCalcTimeDerivatives(const Context& context,
                             Eigen::Ref<Eigen::VectorXd> ydot) const override {
    const Eigen::VectorXd& y = context.as_leaf().get_continuous_state();
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
  }
};

struct Outcome {
  Eigen::Vector3d y;
  long steps;
};

Outcome Solve(std::unique_ptr<Integrator> integrator) {
  Robertson system;
  Simulator simulator(system);
  simulator.set_integrator(std::move(integrator));
  simulator.AdvanceTo(40.0);
  return Outcome{simulator.get_context().as_leaf().get_continuous_state(),
                 simulator.get_integrator().statistics().steps};
}

IntegratorSettings Settings() {
  IntegratorSettings s;
  s.relative_tolerance = 1e-8;
  s.absolute_tolerance = 1e-12;
  return s;
}

void ExpectReference(const Eigen::Vector3d& y, const char* name) {
  // y(40), the value SUNDIALS' own Robertson example prints (7 digits).
  EXPECT_NEAR(y[0], 7.158271e-01, 2e-7) << name;
  EXPECT_NEAR(y[1], 9.185535e-06, 2e-12) << name;
  EXPECT_NEAR(y[2], 2.841637e-01, 2e-7) << name;
}

TEST(StiffIntegration, ImplicitMethodsTakeFarFewerStepsOnRobertson) {
  const Outcome explicit_rk = Solve(std::make_unique<ArkodeIntegrator>(Settings()));
  const Outcome dirk = Solve(std::make_unique<ArkodeIntegrator>(
      Settings(), ArkodeIntegrator::Method::kDiagonallyImplicit));
  const Outcome bdf = Solve(std::make_unique<CvodeIntegrator>(Settings()));
  ExpectReference(explicit_rk.y, "explicit");
  ExpectReference(dirk.y, "DIRK");
  ExpectReference(bdf.y, "BDF");
  EXPECT_GT(explicit_rk.steps, 20 * dirk.steps) << explicit_rk.steps << " vs " << dirk.steps;
  EXPECT_GT(explicit_rk.steps, 20 * bdf.steps) << explicit_rk.steps << " vs " << bdf.steps;
}

}  // namespace
}  // namespace caper
