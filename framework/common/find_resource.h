#pragma once

// Where caper's run-time data lives: the task files and robot files of data/, installed as
// PREFIX/share/caper and mirrored in the build tree as build/share/caper.

#include <stdexcept>
#include <string>

namespace caper {

/// Thrown when the data folder or a file in it cannot be found. The message names every place
/// that was looked in, so a broken install says where it expected its data.
struct ResourceNotFound : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// caper's data folder: $CAPER_DATA_DIR if that is set (it must then be a folder), else
/// PREFIX/share/caper found from the folder of the library that holds this function
/// (PREFIX/lib), else from the running program's (PREFIX/bin). Looked up once and remembered.
/// Throws ResourceNotFound naming each path it tried.
const std::string& DataDirectory();

/// The absolute path of `relative` (e.g. "robots/a1/a1.urdf") inside DataDirectory(). Throws
/// ResourceNotFound naming the full path when there is no such file or folder.
std::string FindResource(const std::string& relative);

}  // namespace caper
