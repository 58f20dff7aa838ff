#pragma once

// Test helper: the models the multibody tests run on (the A1, floating and fixed, and random
// trees).

#include <string>
#include <vector>

#include "models/multibody/urdf_parser.h"
#include "test/models/multibody/random_urdf.h"

namespace caper::multibody::testing {

inline std::string A1Path() { return std::string(CAPER_SOURCE_DIR) + "/data/robots/a1/a1.urdf"; }

inline std::vector<Model> TestModels() {
  std::vector<Model> models;
  models.push_back(ModelFromUrdfFile(A1Path()));
  UrdfOptions fixed;
  fixed.floating_base = false;
  models.push_back(ModelFromUrdfFile(A1Path(), fixed));
  for (unsigned seed = 1; seed <= 12; ++seed) {
    RandomTreeOptions options;
    options.links = 4 + static_cast<int>(seed % 7);
    options.branch_probability = (seed % 3) * 0.3;
    UrdfOptions urdf;
    urdf.floating_base = seed % 2 == 0;
    models.push_back(ModelFromUrdfString(RandomTreeUrdf(seed, options), urdf));
  }
  return models;
}

}  // namespace caper::multibody::testing
