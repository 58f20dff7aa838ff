#pragma once

#include <string>
#include <string_view>

namespace caper {

/// Writes `contents` to `path` so that a reader sees either the old file or the whole new one,
/// never a part: into a temporary file beside it (same folder, so the same file system), then
/// renamed over `path`. A run killed mid-write leaves at most a stray temporary
/// (`.<name>.tmp.<pid>.<n>`), never a truncated `path`. Throws std::runtime_error naming `path`
/// (and the system's reason) if anything fails; the temporary is then removed.
void WriteFileAtomically(const std::string& path, std::string_view contents);

}  // namespace caper
