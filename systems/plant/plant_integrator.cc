#include "systems/plant/plant_integrator.h"

#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/cvode_integrator.h"
#include "framework/simulator/rk4_integrator.h"

namespace caper {

std::unique_ptr<Integrator> MakePlantIntegrator(PlantIntegrator kind) {
  IntegratorSettings settings;
  switch (kind) {
    case PlantIntegrator::kArkodeExplicitMaxStep:
      settings.max_step = 1e-4;
      return std::make_unique<ArkodeIntegrator>(settings);
    case PlantIntegrator::kCvodeBdf:
      return std::make_unique<CvodeIntegrator>(settings, CvodeIntegrator::Method::kBdf);
    case PlantIntegrator::kRk4:
      settings.fixed_step = 1e-4;
      return std::make_unique<Rk4Integrator>(settings);
    case PlantIntegrator::kArkodeExplicit:
      break;
  }
  return std::make_unique<ArkodeIntegrator>(settings);
}

std::string PlantIntegratorName(PlantIntegrator kind) {
  switch (kind) {
    case PlantIntegrator::kArkodeExplicitMaxStep:
      return "arkode_max_step";
    case PlantIntegrator::kCvodeBdf:
      return "cvode_bdf";
    case PlantIntegrator::kRk4:
      return "rk4";
    case PlantIntegrator::kArkodeExplicit:
      break;
  }
  return "arkode";
}

}  // namespace caper
