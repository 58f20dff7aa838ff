#pragma once

#include <memory>
#include <string>

#include "framework/simulator/integrator.h"

namespace caper {

/// The integrators measured on the closed loop of a MultibodyPlant under a 10 kHz joint PD and a
/// 1 kHz outer loop (benchmarks/bench_systems.cc, figures in benchmarks/RESULTS.md):
/// - kArkodeExplicit: ARKODE Dormand-Prince 5(4), rtol 1e-6, atol 1e-8 (the Simulator's default);
/// - kArkodeExplicitMaxStep: the same with max_step = 1e-4 s;
/// - kCvodeBdf: CVODE BDF, same tolerances (restarts at order 1 after every torque change);
/// - kRk4: classic RK4 at a fixed 1e-4 s step.
enum class PlantIntegrator { kArkodeExplicit, kArkodeExplicitMaxStep, kCvodeBdf, kRk4 };

/// The default for a plant in a closed loop with a 10 kHz controller: the fastest of the above at
/// equal outcome. Measured on the A1 drop-and-land loop (2 s): RK4 at 1e-4 s takes 4 derivative
/// evaluations per 0.1 ms tick (40k per simulated second) against ARKODE's ~8.4 (each torque
/// change costs ERKStepReset the first-same-as-last stage, and a Dormand-Prince step is 6-7
/// stages) and CVODE BDF's ~48 (a restart at order 1 with Newton iterations and a
/// difference-quotient Jacobian every tick); the final states agree to 1e-6 m. RK4 is not
/// error-controlled: its fixed 0.1 ms step is also what keeps a touchdown from being stepped
/// over, whatever the controllers' rates. Pick kArkodeExplicit for an error-controlled run.
constexpr PlantIntegrator kDefaultPlantIntegrator = PlantIntegrator::kRk4;

/// A new integrator of the given kind with the settings above.
std::unique_ptr<Integrator> MakePlantIntegrator(PlantIntegrator kind = kDefaultPlantIntegrator);

/// "arkode", "arkode_max_step", "cvode_bdf", "rk4".
std::string PlantIntegratorName(PlantIntegrator kind);

}  // namespace caper
