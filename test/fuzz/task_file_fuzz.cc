// The task loader: any text gets a task or std::invalid_argument naming the file (and line).

#include <stdexcept>
#include <string>

#include "optimization/jump_task/jump_task_loader.h"
#include "test/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    caper::opt::ParseJumpTask(text, "fuzz.yaml");
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("fuzz.yaml", 0) != 0) throw;  // must name the file
  }
  return 0;
}
