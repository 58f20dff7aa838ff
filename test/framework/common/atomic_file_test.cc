#include "framework/common/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/common/find_resource.h"

namespace caper {
namespace {

namespace fs = std::filesystem;

std::string ReadWhole(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(WriteFileAtomically, ReplacesTheWholeFileAndLeavesNothingElse) {
  const fs::path dir = fs::temp_directory_path() / ("caper_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "plan.json";
  std::ofstream(file) << std::string(10000, 'x');
  WriteFileAtomically(file.string(), "short");
  EXPECT_EQ(ReadWhole(file), "short");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, AFolderThatDoesNotExistIsNamed) {
  EXPECT_THAT([] { WriteFileAtomically("/nonexistent/caper/plan.json", "x"); },
              testing::ThrowsMessage<std::runtime_error>(testing::StartsWith(
                  "/nonexistent/caper/plan.json: cannot be written (No such file")));
}

TEST(FindResource, FindsTheShippedDataAndNamesWhatIsMissing) {
  EXPECT_TRUE(fs::is_regular_file(FindResource("robots/a1/a1.urdf")));
  EXPECT_TRUE(fs::is_directory(FindResource("tasks")));
  const std::string missing = (fs::path(DataDirectory()) / "robots/none.urdf").string();
  EXPECT_THAT([] { FindResource("robots/none.urdf"); },
              testing::ThrowsMessage<ResourceNotFound>(
                  testing::StrEq("caper's data file " + missing + " is missing")));
}

}  // namespace
}  // namespace caper
