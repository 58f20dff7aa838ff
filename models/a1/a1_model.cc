#include "models/a1/a1_model.h"

#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"

namespace caper::a1 {

const multibody::Model& A1Model() {
  static const multibody::Model model = [] {
    multibody::UrdfOptions options;
    options.floating_base = true;
    return multibody::ModelFromUrdfFile(A1UrdfPath(), options);
  }();
  return model;
}

}  // namespace caper::a1
