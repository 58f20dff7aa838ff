#include "models/a1/a1_srb_model.h"

#include <stdexcept>
#include <string>

#include "models/a1/a1_parameters.h"
#include "models/multibody/composite_inertia.h"
#include "models/multibody/configuration.h"
#include "models/multibody/urdf_parser.h"

namespace caper::a1 {
namespace {

// The floating-base multibody A1, parsed once (a function-local static: thread-safe).
const multibody::Model& A1Model() {
  static const multibody::Model model = multibody::ModelFromUrdfFile(A1UrdfPath());
  return model;
}

multibody::CompositeInertia CompositeAt(const std::array<double, 3>& leg_pose) {
  const multibody::Model& model = A1Model();
  const A1Parameters params;
  Eigen::VectorXd q = multibody::Neutral(model);
  const std::array<std::string, A1Parameters::kNumJoints> names = params.JointNames();
  const Eigen::Matrix<double, A1Parameters::kNumJoints, 1> angles = params.AllLegs(leg_pose);
  for (int k = 0; k < A1Parameters::kNumJoints; ++k) {
    q[model.idx_q[model.JointIndex(names[k])]] = angles[k];
  }
  multibody::Data data(model);
  return multibody::CompositeRigidBodyInertia(model, data, q);
}

}  // namespace

Eigen::Matrix3d A1TrunkInertia() {
  Eigen::Matrix3d inertia;
  inertia << 0.01683993, 8.3902e-05, 0.000597679,  //
      8.3902e-05, 0.056579028, 2.5134e-05,         //
      0.000597679, 2.5134e-05, 0.064713601;
  return inertia;
}

Eigen::Matrix3d A1CompositeInertia(const std::array<double, 3>& leg_pose) {
  return CompositeAt(leg_pose).inertia_about_com;
}

Eigen::Vector3d A1CompositeCom(const std::array<double, 3>& leg_pose) {
  return CompositeAt(leg_pose).com;
}

Eigen::Matrix3d A1CompositeInertiaCrouch() {
  static const Eigen::Matrix3d inertia = A1CompositeInertia(A1Parameters{}.crouch_leg_pose);
  return inertia;
}

Eigen::Matrix3d A1CompositeInertiaStanding() {
  static const Eigen::Matrix3d inertia = A1CompositeInertia(A1Parameters{}.standing_leg_pose);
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
