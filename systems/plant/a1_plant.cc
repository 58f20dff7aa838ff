#include "systems/plant/a1_plant.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "models/contact/contact_law.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/urdf_parser.h"

namespace caper {

std::unique_ptr<MultibodyPlant> MakeA1Plant(const contact::Terrain& terrain,
                                            MultibodyPlantConfig config) {
  return std::make_unique<MultibodyPlant>(multibody::ModelFromUrdfFile(a1::A1UrdfPath()), terrain,
                                          std::move(config));
}

Eigen::VectorXd A1RestingConfiguration(const MultibodyPlant& plant,
                                       const std::array<double, 3>& leg_pose, double surface_height,
                                       double x, double y, double yaw) {
  const multibody::Model& model = plant.model();
  const a1::A1Parameters parameters;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  const std::array<std::string, a1::A1Parameters::kNumJoints> names = parameters.JointNames();
  for (int j = 0; j < a1::A1Parameters::kNumJoints; ++j) {
    q[model.idx_q[model.JointIndex(names[j])]] = leg_pose[j % a1::A1Parameters::kJointsPerLeg];
  }
  // Base at (x, y, 0), yaw about z: quaternion (0, 0, sin(yaw/2), cos(yaw/2)).
  q[0] = x;
  q[1] = y;
  q[5] = std::sin(0.5 * yaw);
  q[6] = std::cos(0.5 * yaw);
  multibody::Data data(model);
  multibody::ForwardKinematics(model, data, q);
  double lowest = std::numeric_limits<double>::infinity();
  for (const PlantContactPoint& point : plant.contact_points()) {
    if (point.foot < 0) continue;
    const double bottom = data.oMi[point.body].ActPoint(point.position).z() - point.radius;
    lowest = std::min(lowest, bottom);
  }
  if (!std::isfinite(lowest)) {
    throw std::invalid_argument("A1RestingConfiguration: the plant has no feet");
  }
  const MultibodyPlantConfig& config = plant.default_config();
  const double g = config.gravity ? -model.gravity.z() : 0.0;
  const double sink = g > 0 ? contact::StaticPenetration(model.TotalMass() * g / plant.num_feet(),
                                                         config.contact.stiffness)
                            : 0.0;
  q[2] = surface_height - lowest - sink;
  return q;
}

}  // namespace caper
