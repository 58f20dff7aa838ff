#include "optimization/jump_task/task_terrain.h"

#include <stdexcept>
#include <string>

namespace caper::opt {

contact::Terrain TaskTerrain(const JumpTask& task) {
  contact::Terrain terrain;
  for (const Platform& platform : task.platforms) {
    try {
      terrain.AddBox(platform.center, 0.5 * platform.size);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("task '" + task.name + "': platform '" + platform.name +
                                  "': " + e.what());
    }
  }
  return terrain;
}

}  // namespace caper::opt
