// The simulator's event loop does not allocate: after a warm-up, advancing the mass-spring-damper
// diagram (two periodic PD updates, SUNDIALS integration, a periodic log with room reserved)
// performs no heap allocation through operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "examples/mass_spring_damper/mass_spring_damper.h"
#include "examples/mass_spring_damper/mass_spring_damper_diagram.h"
#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/cvode_integrator.h"
#include "framework/simulator/rk4_integrator.h"
#include "framework/simulator/simulator.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Counting replacements for the global allocation functions of this test binary.
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace caper {
namespace {

long AllocationsWhileAdvancing(std::unique_ptr<Integrator> integrator) {
  examples::MassSpringDamperSetup setup;
  setup.log_period = 1e-3;
  auto diagram = examples::BuildMassSpringDamperDiagram(setup);
  Simulator simulator(*diagram);
  simulator.set_integrator(std::move(integrator));
  simulator.AdvanceTo(0.1);  // warm-up: buffers reach their sizes
  g_allocations = 0;
  g_counting = true;
  simulator.AdvanceTo(0.2);
  g_counting = false;
  return g_allocations.load();
}

TEST(SimulatorAllocation, EventLoopDoesNotAllocate) {
  IntegratorSettings fixed;
  fixed.fixed_step = 1e-4;
  EXPECT_EQ(AllocationsWhileAdvancing(std::make_unique<ArkodeIntegrator>()), 0) << "ARKODE";
  EXPECT_EQ(AllocationsWhileAdvancing(std::make_unique<CvodeIntegrator>()), 0) << "CVODE";
  EXPECT_EQ(AllocationsWhileAdvancing(std::make_unique<Rk4Integrator>(fixed)), 0) << "RK4";
}

}  // namespace
}  // namespace caper
