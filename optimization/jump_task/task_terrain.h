#pragma once

#include "models/contact/terrain.h"
#include "optimization/jump_task/jump_task.h"

namespace caper::opt {

/// The terrain of a task: the ground plane z = 0 and one box per platform. The plant, the
/// transcriptions and the report all see the same surfaces through this.
/// Throws std::invalid_argument (from Terrain::AddBox) naming the platform if its size is not
/// positive or a coordinate is not finite.
contact::Terrain TaskTerrain(const JumpTask& task);

}  // namespace caper::opt
