#pragma once

#include <string>
#include <vector>

#include "models/a1/a1_parameters.h"
#include "models/multibody/model.h"
#include "models/multibody/urdf_parser.h"

namespace caper::test {

/// The project's A1 model, as the plant and the planners load it.
inline multibody::Model A1Model() { return multibody::ModelFromUrdfFile(a1::A1UrdfPath()); }

/// The A1's foot frames in the controllers' leg order.
inline const std::vector<std::string> kA1FootFrames{"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

}  // namespace caper::test
