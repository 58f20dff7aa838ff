#pragma once

#include "models/multibody/model.h"

namespace caper::a1 {

/// The A1's multibody model with a floating base, parsed from its URDF (A1UrdfPath()) once and
/// kept: the nominal robot that planners and controllers know. Throws what the parser throws
/// (ResourceNotFound for a missing data folder), and again on the next call.
const multibody::Model& A1Model();

}  // namespace caper::a1
