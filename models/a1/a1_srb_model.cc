#include "models/a1/a1_srb_model.h"

#include <stdexcept>

#include "models/a1/a1_parameters.h"

namespace caper::a1 {

Eigen::Matrix3d A1TrunkInertia() {
  Eigen::Matrix3d inertia;
  inertia << 0.01683993, 8.3902e-05, 0.000597679,  //
      8.3902e-05, 0.056579028, 2.5134e-05,         //
      0.000597679, 2.5134e-05, 0.064713601;
  return inertia;
}

srb::SrbModel<double> MakeA1SrbModel(A1SrbInertia inertia) {
  const double mass = A1Parameters{}.total_mass;
  switch (inertia) {
    case A1SrbInertia::kCompositeCrouch:
      return srb::SrbModel<double>(mass, kA1CompositeInertiaCrouch.asDiagonal());
    case A1SrbInertia::kCompositeStanding:
      return srb::SrbModel<double>(mass, kA1CompositeInertiaStanding.asDiagonal());
    case A1SrbInertia::kTrunkOnly:
      return srb::SrbModel<double>(mass, A1TrunkInertia());
  }
  throw std::invalid_argument("MakeA1SrbModel: unknown inertia option");
}

}  // namespace caper::a1
