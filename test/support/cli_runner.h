#pragma once

// Runs the built `caper` binary (CAPER_CLI, set by the test's CMake target) with arguments and
// captures its exit code, stdout and stderr: the CLI tests' one way to call the tool.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace caper::testing {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string ReadFileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// A fresh folder under the system temp dir, unique to this process and `name`.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("caper_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CliResult RunCaper(const std::string& args) {
  const std::filesystem::path dir = FreshTempDir("cli_io");
  const std::string command = std::string(CAPER_CLI) + " " + args + " > " +
                              (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  CliResult result;
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadFileText(dir / "out.txt");
  result.err = ReadFileText(dir / "err.txt");
  return result;
}

}  // namespace caper::testing
