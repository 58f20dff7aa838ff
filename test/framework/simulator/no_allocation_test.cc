// The simulator's event loop does not allocate: after a warm-up, advancing the mass-spring-damper
// diagram (two periodic PD updates, SUNDIALS integration, a periodic log with room reserved)
// performs no heap allocation (malloc is counted, which SUNDIALS' own buffers go through too).

#include <gtest/gtest.h>

#include "examples/mass_spring_damper/mass_spring_damper.h"
#include "examples/mass_spring_damper/mass_spring_damper_diagram.h"
#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/rk4_integrator.h"
#include "framework/simulator/simulator.h"
#include "test/support/allocation_counter.h"

namespace caper {
namespace {

long AllocationsWhileAdvancing(std::unique_ptr<Integrator> integrator) {
  examples::MassSpringDamperSetup setup;
  setup.log_period = 1e-3;
  auto diagram = examples::BuildMassSpringDamperDiagram(setup);
  Simulator simulator(*diagram);
  simulator.set_integrator(std::move(integrator));
  simulator.AdvanceTo(0.1);  // warm-up: buffers reach their sizes
  test::AllocationCounter counter;
  simulator.AdvanceTo(0.2);
  return counter.count();
}

TEST(SimulatorAllocation, EventLoopDoesNotAllocate) {
  IntegratorSettings fixed;
  fixed.fixed_step = 1e-4;
  EXPECT_EQ(AllocationsWhileAdvancing(std::make_unique<ArkodeIntegrator>()), 0) << "ARKODE";
  // Not CVODE: its CVodeReInit (SUNDIALS 6.4) allocates a few small blocks per restart, and a
  // 10 kHz input restarts it at every tick; one more reason ARKODE or RK4 suit the closed loop.
  EXPECT_EQ(AllocationsWhileAdvancing(std::make_unique<Rk4Integrator>(fixed)), 0) << "RK4";
}

}  // namespace
}  // namespace caper
