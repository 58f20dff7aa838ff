#pragma once

#include <array>
#include <memory>

#include <Eigen/Core>

#include "models/a1/a1_parameters.h"
#include "models/contact/terrain.h"
#include "systems/plant/multibody_plant.h"

namespace caper {

/// The Unitree A1 (data/robots/a1/a1.urdf, floating base) as a MultibodyPlant on `terrain`: feet
/// FR, FL, RR, RL (`contact_forces` in that order), knee spheres and the trunk box's corners as
/// crash points, the URDF's damping, friction and effort limits. `tau` is the 12 joint torques in
/// A1Parameters::JointNames() order.
/// Throws: what the URDF parser and the MultibodyPlant constructor throw.
std::unique_ptr<MultibodyPlant> MakeA1Plant(const contact::Terrain& terrain = {},
                                            MultibodyPlantConfig config = {});

/// An A1 configuration q (19) with every leg at `leg_pose` (hip, thigh, calf; rad), the trunk
/// level at (x, y) with heading `yaw` (rad), and its height chosen so that the lowest foot sphere
/// rests on a surface at `surface_height` (m), sunk by the static penetration of the contact law
/// under a quarter of the robot's weight (for the plant's default contact parameters and
/// gravity). With the feet level (the same pose on every leg), all four rest at once.
/// Throws: std::invalid_argument if the plant's model is not the A1's (a joint name is missing).
Eigen::VectorXd A1RestingConfiguration(const MultibodyPlant& plant,
                                       const std::array<double, 3>& leg_pose, double surface_height,
                                       double x = 0.0, double y = 0.0, double yaw = 0.0);

}  // namespace caper
