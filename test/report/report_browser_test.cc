// The report in a real browser: headless Chromium loads report.html from disk with the network off
// (report/web/test/browser_check.mjs, puppeteer-core), checks for console and page errors and
// requests leaving the file, presses Play and checks that the replay time advances, and takes a
// screenshot. Skipped only when chromium is absent outside CI; under CI (CI set) it must run.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/report.h"
#include "test/report/png_check.h"
#include "test/report/synthetic_run.h"

namespace caper::report {
namespace {
namespace fs = std::filesystem;

std::string FindChromium() {
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(path)) return path;
  }
  return "";
}

nlohmann::json RunBrowserCheck(const std::string& html, const std::string& screenshot) {
  const std::string chromium = FindChromium();
  const std::string out = screenshot + ".json";
  const std::string command = "cd '" + std::string(CAPER_REPORT_WEB_DIR) +
                              "' && node browser_check.mjs --chromium '" + chromium + "' --page '" +
                              html + "' --screenshot '" + screenshot + "' > '" + out + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json result;
  try {
    // The last line is the script's JSON (anything before it is node's own output).
    std::string last, line;
    while (std::getline(text, line)) {
      if (!line.empty()) last = line;
    }
    result = nlohmann::json::parse(last);
  } catch (const std::exception&) {
    result = {{"ok", false}, {"failure", "browser_check.mjs printed: " + text.str()}};
  }
  result["exit_code"] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (FindChromium().empty()) {
      if (std::getenv("CI") != nullptr) {
        FAIL() << "chromium is not installed under CI: scripts/install-deps installs it";
      }
      GTEST_SKIP() << "chromium is not installed (scripts/install-deps installs it); the "
                      "browser test runs wherever it is, and always under CI";
    }
  }
};

TEST_F(ReportBrowserTest, ReplayPlaysOfflineWithoutConsoleErrors) {
  const std::string dir = testing::FreshTestDir();
  testing::WriteSyntheticRun(dir);
  ReportOptions options;
  options.png = false;
  const ReportResult report = WriteReport(dir, options);
  const std::string screenshot = (fs::path(dir) / "screenshot.png").string();
  const nlohmann::json result = RunBrowserCheck(report.html_path, screenshot);
  EXPECT_TRUE(result.value("ok", false)) << result.dump(2);
  EXPECT_EQ(result.value("exit_code", -1), 0) << result.dump(2);
  EXPECT_TRUE(result["console_errors"].empty()) << result.dump(2);
  EXPECT_TRUE(result["page_errors"].empty()) << result.dump(2);
  EXPECT_TRUE(result["blocked_requests"].empty()) << result.dump(2);
  EXPECT_TRUE(result.value("webgl", false)) << "no WebGL in headless Chromium: " << result.dump(2);
  ASSERT_TRUE(result["time_after"].is_number()) << result.dump(2);
  EXPECT_GT(result["time_after"].get<double>(), result["time_before"].get<double>() + 0.05);
  EXPECT_EQ(result.value("verdict", ""), "ok");
  // com, orientation, per leg joints, torques and speeds, two force plots, mode.
  EXPECT_EQ(result.value("plots", 0), 17);
  const testing::PngStats png = testing::AnalyzePng(screenshot);
  ASSERT_TRUE(png.ok) << png.error;
  EXPECT_EQ(png.width, 1400);
  EXPECT_GT(png.ink_fraction, 0.1);
  EXPECT_GT(png.distinct_colors, 100);
}

TEST_F(ReportBrowserTest, FailedRunPageLoadsAndShowsTheFailure) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.write_logs = false;
  options.success = false;
  testing::WriteSyntheticRun(dir, options);
  const ReportResult report = WriteReport(dir);
  const std::string screenshot = (fs::path(dir) / "screenshot.png").string();
  const nlohmann::json result = RunBrowserCheck(report.html_path, screenshot);
  EXPECT_TRUE(result.value("ok", false)) << result.dump(2);
  EXPECT_EQ(result.value("verdict", ""), "failed");
  EXPECT_TRUE(fs::exists(screenshot));
}

}  // namespace
}  // namespace caper::report
