#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/simulator/integrator.h"

namespace caper {

/// The integrators measured on the closed loop of a MultibodyPlant under a 10 kHz joint PD and a
/// 1 kHz outer loop (benchmarks/bench_systems.cc; benchmarks/RESULTS.md, "systems: plant"):
/// - kArkodeExplicit: ARKODE Dormand-Prince 5(4), rtol 1e-6, atol 1e-8 (the Simulator's default);
/// - kArkodeExplicitMaxStep: the same with max_step = 1e-4 s;
/// - kCvodeBdf: CVODE BDF, same tolerances (restarts at order 1 after every torque change);
/// - kRk4: classic RK4 at a fixed 1e-4 s step.
/// - kArkodeRk4: ARKODE ERKStep with the classical RK4 table at a fixed 1e-4 s step (the same
///   method as kRk4, on SUNDIALS);
/// - kArkodeHeun: ARKODE ERKStep with Heun's method (the 2-stage explicit trapezoid, ARKODE's
///   HEUN_EULER_2_1_2 without its embedding) at a fixed 1e-4 s step;
/// - kArkodeKnothWolke: ARKODE's 3-stage 3rd-order KNOTH_WOLKE_3_3 at a fixed 1e-4 s step.
enum class PlantIntegrator {
  kArkodeExplicit,
  kArkodeExplicitMaxStep,
  kCvodeBdf,
  kRk4,
  kArkodeRk4,
  kArkodeHeun,
  kArkodeKnothWolke,
};

/// The default for a plant in a closed loop with a 10 kHz controller: the fastest of the above at
/// equal outcome. Every torque change restarts the integrator: RK4 at 1e-4 s takes its 4
/// derivative evaluations per 0.1 ms tick, ARKODE pays the first-same-as-last stage again
/// (ERKStepReset) on top of a 6-7 stage Dormand-Prince step, and CVODE BDF restarts at order 1
/// with Newton iterations and a difference-quotient Jacobian every tick. On the A1 drop-and-land
/// loop the four measured there end in the same state to 1e-6 m, and RK4 is the fastest (figures
/// in the section named above). RK4 is not error-controlled: its fixed 0.1 ms step is also what
/// keeps a touchdown from being stepped over, whatever the controllers' rates. Pick
/// kArkodeExplicit for an error-controlled run.
constexpr PlantIntegrator kDefaultPlantIntegrator = PlantIntegrator::kArkodeHeun;

/// Every kind, in declaration order.
std::vector<PlantIntegrator> AllPlantIntegrators();

/// A new integrator of the given kind with the settings above.
std::unique_ptr<Integrator> MakePlantIntegrator(PlantIntegrator kind = kDefaultPlantIntegrator);

/// "arkode", "arkode_max_step", "cvode_bdf", "rk4".
std::string PlantIntegratorName(PlantIntegrator kind);

}  // namespace caper
