#pragma once

#include <cstdio>
#include <exception>

namespace caper::bench {

/// Runs a timing program's body; an exception (a bad task name or file, an invalid option)
/// becomes one line "<program>: <message>" on stderr and exit code 2 instead of a terminate.
inline int GuardedMain(const char* program, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  }
}

}  // namespace caper::bench
