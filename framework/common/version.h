#pragma once

#include <string_view>

namespace caper {

/// The project's version (CMakeLists.txt, project(VERSION)), e.g. "0.1.0".
std::string_view CaperVersion();

/// The source revision this library was built from: the git commit, with "+dirty.<hash of the
/// diff>" when the checkout had uncommitted changes, or "unknown" outside a git checkout.
/// Refreshed at every build (cmake/CaperRevision.cmake).
std::string_view CaperSourceRevision();

}  // namespace caper
