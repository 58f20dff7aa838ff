#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/simulator/integrator.h"

namespace caper {

/// The integrators measured on the closed loop of a MultibodyPlant under a 10 kHz joint PD and a
/// 1 kHz outer loop (benchmarks/bench_closed_loop.cc, bench_systems.cc; benchmarks/RESULTS.md,
/// "The plant and closed-loop simulation speed"):
/// - kArkodeExplicit: ARKODE Dormand-Prince 5(4), rtol 1e-6, atol 1e-8 (the Simulator's default);
/// - kArkodeExplicitMaxStep: the same with max_step = 1e-4 s;
/// - kCvodeBdf: CVODE BDF, same tolerances (restarts at order 1 after every torque change);
/// - kRk4: the plain classical RK4 at a fixed 1e-4 s step (the reference);
/// - kArkodeRk4: the same RK4 on ARKODE's ARKStep, fixed 1e-4 s;
/// - kArkodeRalston: ARKODE ARKStep with Ralston's 2-stage 2nd-order method, fixed 1e-4 s;
/// - kArkodeKnothWolke: ARKODE's 3-stage 3rd-order KNOTH_WOLKE_3_3, fixed 1e-4 s.
enum class PlantIntegrator {
  kArkodeExplicit,
  kArkodeExplicitMaxStep,
  kCvodeBdf,
  kRk4,
  kArkodeRk4,
  kArkodeRalston,
  kArkodeKnothWolke,
};

/// The default for a plant in a closed loop with a 10 kHz controller. The joint PD changes the
/// torque every 0.1 ms, so no step can be longer; a one-step method at exactly that step, whose
/// stages are all evaluated afresh (ARKStep: a new torque restarts nothing), is the cheapest, and
/// at 0.1 ms the plant's fastest modes (contact, stiff joint PD) are far inside any explicit
/// method's stability region (ω·h ≈ 0.04), so a 2nd-order method lands every jump as RK4 does at
/// half its evaluations. Not error-controlled: the fixed step is also what keeps a touchdown from
/// being stepped over. Pick kArkodeExplicit for an error-controlled run.
constexpr PlantIntegrator kDefaultPlantIntegrator = PlantIntegrator::kArkodeRalston;

/// Every kind, in declaration order.
std::vector<PlantIntegrator> AllPlantIntegrators();

/// A new integrator of the given kind with the settings above.
std::unique_ptr<Integrator> MakePlantIntegrator(PlantIntegrator kind = kDefaultPlantIntegrator);

/// "arkode", "arkode_max_step", "cvode_bdf", "rk4".
std::string PlantIntegratorName(PlantIntegrator kind);

}  // namespace caper
