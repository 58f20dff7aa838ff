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

Eigen::Matrix3d A1CompositeInertiaCrouch() {
  Eigen::Matrix3d inertia;
  inertia << 0.11091, -0.00014085, -0.0065781,  //
      -0.00014085, 0.36140, -8.4075e-05,        //
      -0.0065781, -8.4075e-05, 0.42241;
  return inertia;
}

Eigen::Matrix3d A1CompositeInertiaStanding() {
  Eigen::Matrix3d inertia;
  inertia << 0.14080, -0.00011378, -0.010240,  //
      -0.00011378, 0.38099, -0.00017810,       //
      -0.010240, -0.00017810, 0.41210;
  return inertia;
}

srb::SrbModel<double> MakeA1SrbModel(A1SrbInertia inertia) {
  const double mass = A1Parameters{}.total_mass;
  switch (inertia) {
    case A1SrbInertia::kCompositeCrouch:
      return srb::SrbModel<double>(mass, A1CompositeInertiaCrouch());
    case A1SrbInertia::kCompositeStanding:
      return srb::SrbModel<double>(mass, A1CompositeInertiaStanding());
    case A1SrbInertia::kTrunkOnly:
      return srb::SrbModel<double>(mass, A1TrunkInertia());
  }
  throw std::invalid_argument("MakeA1SrbModel: unknown inertia option");
}

}  // namespace caper::a1
