// The URDF loader: any text gets a model or one std::runtime_error naming the source.

#include <stdexcept>
#include <string>

#include "models/multibody/urdf_parser.h"
#include "test/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  caper::multibody::UrdfOptions options;
  options.source_name = "fuzz.urdf";
  try {
    caper::multibody::ModelFromUrdfString(text, options);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz.urdf", 0) != 0) throw;
  }
  return 0;
}
