#include "framework/common/find_resource.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#if !defined(CAPER_DATA_FROM_LIBDIR) || !defined(CAPER_DATA_FROM_BINDIR)
#error \
    "CAPER_DATA_FROM_LIBDIR and CAPER_DATA_FROM_BINDIR must be defined (framework/CMakeLists.txt)"
#endif

namespace caper {
namespace fs = std::filesystem;
namespace {

// The folder of the shared object that holds this code (or of the program, when it is linked
// statically).
fs::path ModuleDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&DataDirectory), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code error;
  const fs::path module = fs::canonical(info.dli_fname, error);
  return error ? fs::path{} : module.parent_path();
}

fs::path ProgramDirectory() {
  std::error_code error;
  const fs::path program = fs::canonical("/proc/self/exe", error);
  return error ? fs::path{} : program.parent_path();
}

std::string LocateDataDirectory() {
  if (const char* env = std::getenv("CAPER_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code error;
    if (!fs::is_directory(env, error)) {
      throw ResourceNotFound(std::string("CAPER_DATA_DIR=") + env + " is not a folder");
    }
    return fs::absolute(env).lexically_normal().string();
  }
  // The paths from the library and program folders to the data folder are relative (the install
  // layout's, which the build tree mirrors), so a moved install still finds its data.
  std::vector<fs::path> candidates;
  for (const auto& [dir, to_data] : {std::pair{ModuleDirectory(), CAPER_DATA_FROM_LIBDIR},
                                     std::pair{ProgramDirectory(), CAPER_DATA_FROM_BINDIR}}) {
    if (dir.empty()) continue;
    const fs::path candidate = (dir / to_data).lexically_normal();
    bool seen = false;
    for (const fs::path& c : candidates) seen = seen || c == candidate;
    if (!seen) candidates.push_back(candidate);
  }
  std::string tried;
  for (const fs::path& candidate : candidates) {
    std::error_code error;
    if (fs::is_directory(candidate, error)) return candidate.string();
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw ResourceNotFound(
      "caper's data folder is missing: looked in " +
      (tried.empty() ? std::string("no place (the library's path is unknown)") : tried) +
      "; set CAPER_DATA_DIR to the folder that holds tasks/ and robots/");
}

}  // namespace

const std::string& DataDirectory() {
  // Thread-safe once (C++11 magic statics); a failed lookup throws and is retried next call.
  static const std::string dir = LocateDataDirectory();
  return dir;
}

std::string FindResource(const std::string& relative) {
  const fs::path path = fs::path(DataDirectory()) / relative;
  std::error_code error;
  if (!fs::exists(path, error)) {
    throw ResourceNotFound("caper's data file " + path.string() + " is missing");
  }
  return path.string();
}

}  // namespace caper
