#include "report/report.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>

#include "report/report_input_error.h"
#include "test/report/png_check.h"
#include "test/report/synthetic_run.h"

namespace caper::report {
namespace {
namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReportTest, WritesHtmlAndNonBlankPngs) {
  const std::string dir = testing::FreshTestDir();
  testing::WriteSyntheticRun(dir);
  const ReportResult result = WriteReport(dir);
  EXPECT_EQ(result.verdict.level, "ok") << result.verdict.headline;
  ASSERT_TRUE(fs::exists(result.html_path));
  const std::string html = ReadAll(result.html_path);
  EXPECT_GT(html.size(), 300'000u);  // three.js and uPlot are inlined
  EXPECT_NE(html.find("data-verdict=\"ok\""), std::string::npos);
  EXPECT_NE(html.find("Jump succeeded: landed 0.021 m from the target"), std::string::npos);
  EXPECT_NE(html.find("synthetic_hop"), std::string::npos);
  // The snapshot strip is embedded (a PNG's signature in base64), not linked.
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);
  // The description's "<" is escaped in the summary and in the JSON data block.
  EXPECT_EQ(html.find("<not a simulation>"), std::string::npos);
  // Nothing to fetch: no external script, stylesheet or image.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);

  const std::vector<std::string> expected{"com",    "orientation", "joints", "torques",
                                          "speeds", "forces",      "mode",   "snapshots"};
  ASSERT_EQ(result.png_paths.size(), expected.size());
  for (const std::string& name : expected) {
    const std::string path = (fs::path(dir) / "plots" / (name + ".png")).string();
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_GT(fs::file_size(path), 10'000u) << path;
    const testing::PngStats png = testing::AnalyzePng(path);
    ASSERT_TRUE(png.ok) << path << ": " << png.error;
    EXPECT_GE(png.width, 600) << path;
    EXPECT_GE(png.height, 150) << path;
    EXPECT_GT(png.ink_fraction, 0.02) << path;  // curves, axes, text: not a blank canvas
    EXPECT_GT(png.distinct_colors, 20) << path;
  }
  // The strip holds 8 panels side by side.
  const testing::PngStats strip = testing::AnalyzePng(fs::path(dir) / "plots" / "snapshots.png");
  EXPECT_GT(strip.width, 4 * strip.height);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "plots" / "plots.gp"));
}

TEST(ReportTest, LimitViolationStandsOut) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.peak_torque_nm = 41.0;
  testing::WriteSyntheticRun(dir, options);
  ReportOptions report;
  report.png = false;
  const ReportResult result = WriteReport(dir, report);
  EXPECT_EQ(result.verdict.level, "warn");
  const std::string html = ReadAll(result.html_path);
  EXPECT_NE(html.find("class=\"violation\""), std::string::npos);
  EXPECT_NE(html.find("exceeds the limit 33.50 N·m"), std::string::npos);
  EXPECT_TRUE(result.png_paths.empty());
}

TEST(ReportTest, FailedPlanStillRendersAndShowsTheFailure) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.write_logs = false;
  testing::WriteSyntheticRun(dir, options);
  nlohmann::json summary = testing::SyntheticSummary(options);
  summary["srb"]["status"] = "infeasible (Ipopt: Infeasible_Problem_Detected)";
  summary.erase("full_body");
  summary.erase("simulation");
  std::ofstream(fs::path(dir) / "summary.json") << summary.dump();
  const ReportResult result = WriteReport(dir);
  EXPECT_EQ(result.verdict.level, "failed");
  EXPECT_TRUE(result.png_paths.empty());  // nothing was logged, so nothing to plot
  const std::string html = ReadAll(result.html_path);
  EXPECT_NE(html.find("class=\"banner failed\""), std::string::npos);
  EXPECT_NE(html.find("Run FAILED: SRB contact-timing optimization failed: infeasible"),
            std::string::npos);
  EXPECT_NE(html.find("Closed-loop simulation: did not run"), std::string::npos);
}

TEST(ReportTest, FailedSimulationQuotesItsReason) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.success = false;
  testing::WriteSyntheticRun(dir, options);
  ReportOptions report;
  report.png = false;
  const ReportResult result = WriteReport(dir, report);
  EXPECT_EQ(result.verdict.level, "failed");
  EXPECT_EQ(result.verdict.headline,
            "Run FAILED: Simulation failed: the trunk hit the ground at t = 0.71 s");
  const std::string html = ReadAll(result.html_path);
  EXPECT_NE(html.find("the trunk hit the ground at t = 0.71 s"), std::string::npos);
}

TEST(ReportTest, WithoutSimulationLogsThePlanIsReplayedAndPlotted) {
  const std::string dir = testing::FreshTestDir();
  testing::SyntheticRunOptions options;
  options.write_logs = false;
  options.write_plan = true;
  testing::WriteSyntheticRun(dir, options);
  nlohmann::json summary = testing::SyntheticSummary(options);
  summary.erase("simulation");
  std::ofstream(fs::path(dir) / "summary.json") << summary.dump();
  const ReportResult result = WriteReport(dir);
  EXPECT_EQ(result.verdict.level, "failed");
  const std::string html = ReadAll(result.html_path);
  EXPECT_NE(html.find("\"source\":\"plan\""), std::string::npos);
  EXPECT_NE(html.find("Planned: FR joint torques"), std::string::npos);
  // Base, orientation, joints, torques and the strip: from the plan; no speeds, forces or mode.
  std::vector<std::string> names;
  for (const std::string& path : result.png_paths) names.push_back(fs::path(path).stem());
  EXPECT_EQ(names,
            (std::vector<std::string>{"com", "orientation", "joints", "torques", "snapshots"}));
  for (const std::string& path : result.png_paths) {
    EXPECT_GT(testing::AnalyzePng(path).ink_fraction, 0.02) << path;
  }
}

TEST(ReportTest, GnuplotFailureStillLeavesThePage) {
  const std::string dir = testing::FreshTestDir();
  testing::WriteSyntheticRun(dir);
  ReportOptions options;
  options.gnuplot = "/nonexistent/gnuplot";
  try {
    WriteReport(dir, options);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run /nonexistent/gnuplot"), std::string::npos)
        << e.what();
  }
  const std::string html = ReadAll((fs::path(dir) / "report.html").string());
  EXPECT_NE(html.find("data-verdict=\"ok\""), std::string::npos);
  EXPECT_EQ(html.find("data:image/png"), std::string::npos);
}

std::string InputError(const std::string& dir) {
  try {
    WriteReport(dir);
  } catch (const ReportInputError& e) {
    return e.what();
  }
  return "(no ReportInputError)";
}

TEST(ReportTest, BadInputIsOneLineNamingFileAndColumn) {
  const std::string dir = testing::FreshTestDir();
  EXPECT_EQ(InputError(dir + "/missing"), dir + "/missing: not a run directory");
  EXPECT_NE(InputError(dir).find("summary.json: missing"), std::string::npos);
  std::ofstream(fs::path(dir) / "summary.json") << "{\"task\": \"x\", ";
  EXPECT_NE(InputError(dir).find("summary.json: not valid JSON"), std::string::npos);
  std::ofstream(fs::path(dir) / "summary.json") << "{\"task\": \"x\", \"joints\": 3}";
  EXPECT_NE(InputError(dir).find("'joints' is not a non-empty list"), std::string::npos);

  testing::WriteSyntheticRun(dir);
  // Rename one column of state.csv's header.
  const fs::path state = fs::path(dir) / "state.csv";
  std::string text = ReadAll(state.string());
  text.replace(text.find(",FR_thigh,"), 10, ",FR_thigk,");
  std::ofstream(state) << text;
  const std::string error = InputError(dir);
  EXPECT_NE(error.find("state.csv: no column 'FR_thigh'"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

// Damaged logs are bad input, never a green page: a header without rows, a missing log of a run
// that simulated, a non-finite number, time that does not increase, a log cut short; and the
// page from before does not stay behind looking current.
TEST(ReportTest, DamagedLogsAreBadInputAndTakeThePageFromBeforeWithThem) {
  const std::string dir = testing::FreshTestDir();
  const fs::path state = fs::path(dir) / "state.csv";
  const fs::path page = fs::path(dir) / "report.html";
  const auto rewrite_state = [&](const std::function<void(std::vector<std::string>*)>& edit) {
    testing::WriteSyntheticRun(dir);
    ReportOptions options;
    options.png = false;
    WriteReport(dir, options);  // a good page first
    ASSERT_TRUE(fs::exists(page));
    std::istringstream in(ReadAll(state.string()));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    edit(&lines);
    std::ofstream out(state);
    for (const std::string& line : lines) out << line << "\n";
  };
  rewrite_state([](std::vector<std::string>* lines) { lines->resize(1); });
  EXPECT_EQ(InputError(dir), state.string() + ": no rows (only a header)");
  EXPECT_FALSE(fs::exists(page));
  rewrite_state([](std::vector<std::string>* lines) {
    std::string& row = (*lines)[3];
    row = row.substr(0, row.find(',')) + ",nan" + row.substr(row.find(',', row.find(',') + 1));
  });
  EXPECT_EQ(InputError(dir), state.string() + ":4: column 'x': nan is not a finite number");
  rewrite_state([](std::vector<std::string>* lines) { std::swap((*lines)[2], (*lines)[3]); });
  EXPECT_NE(InputError(dir).find(state.string() + ":4: column 'time': "), std::string::npos);
  EXPECT_NE(InputError(dir).find("(time must increase)"), std::string::npos);

  testing::WriteSyntheticRun(dir);
  fs::remove(fs::path(dir) / "torque.csv");
  EXPECT_EQ(InputError(dir), (fs::path(dir) / "torque.csv").string() + ": missing, but " +
                                 (fs::path(dir) / "summary.json").string() + " has a simulation");
  testing::WriteSyntheticRun(dir);
  nlohmann::json summary = testing::SyntheticSummary({});
  summary["simulation"]["simulated_time_s"] = 100.0;
  std::ofstream(fs::path(dir) / "summary.json") << summary.dump();
  EXPECT_NE(InputError(dir).find("before the simulated 100 s"), std::string::npos);
}

// `caper report` itself: exit codes and one-line errors.
int RunCli(const std::string& arguments, std::string* err) {
  const std::string err_file = testing::FreshTestDir("_stderr") + "/err.txt";
  const std::string command =
      std::string(CAPER_CLI) + " report " + arguments + " >/dev/null 2>" + err_file;
  const int status = std::system(command.c_str());
  *err = ReadAll(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ReportTest, CliExitCodes) {
  const std::string dir = testing::FreshTestDir();
  std::string err;
  EXPECT_EQ(RunCli("", &err), 2);
  EXPECT_EQ(err, "caper report: missing DIR (usage: caper report DIR; see --help)\n");
  EXPECT_EQ(RunCli(dir + "/nope", &err), 2);
  EXPECT_EQ(err, "caper report: " + dir + "/nope: not a run directory\n");
  std::ofstream(fs::path(dir) / "summary.json") << "[1, 2";
  EXPECT_EQ(RunCli(dir, &err), 2);
  EXPECT_NE(err.find("summary.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);

  testing::WriteSyntheticRun(dir);
  const fs::path torque = fs::path(dir) / "torque.csv";
  const std::string good = ReadAll(torque.string());
  std::string bad = good;
  bad.replace(bad.find("RL_calf"), 7, "RL_knee");
  std::ofstream(torque) << bad;
  EXPECT_EQ(RunCli(dir, &err), 2);
  EXPECT_NE(err.find("torque.csv: no column 'RL_calf'"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  std::ofstream(torque) << good;
  EXPECT_EQ(RunCli(dir + " --no-png", &err), 0) << err;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "report.html"));
  EXPECT_NE(RunCli(dir + " --snapshots 0", &err), 0) << err;  // rejected by CLI11's range check

  // A write that fails (a file-size limit stands in for a full disk: report.html is far over
  // 64 KiB): exit 1 naming the file, and neither half a page nor the page from before.
  ASSERT_TRUE(fs::exists(fs::path(dir) / "report.html"));
  const std::string err_file = testing::FreshTestDir("_stderr") + "/err.txt";
  const std::string limited = "bash -c \"trap '' XFSZ; ulimit -f 64; " + std::string(CAPER_CLI) +
                              " report " + dir + " --no-png\" >/dev/null 2>" + err_file;
  const int status = std::system(limited.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  err = ReadAll(err_file);
  EXPECT_NE(err.find((fs::path(dir) / "report.html").string() + ": write failed"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "report.html"));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".report.html.tmp"), std::string::npos);
  }
}

}  // namespace
}  // namespace caper::report
