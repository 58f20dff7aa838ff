#include "apps/caper/report_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/caper/option_checks.h"
#include "report/report.h"
#include "report/report_input_error.h"

namespace caper::cli {
namespace {

struct ReportCommandOptions {
  std::string dir;
  bool json = false;
  bool no_png = false;
  bool no_html = false;
  int snapshots = 8;
  double rate_hz = 100;
};

int Run(const ReportCommandOptions& options) {
  report::ReportOptions report;
  report.html = !options.no_html;
  report.png = !options.no_png;
  report.snapshots = options.snapshots;
  report.replay_rate_hz = options.rate_hz;
  const report::ReportResult result = report::WriteReport(options.dir, report);
  if (options.json) {
    nlohmann::ordered_json out;
    out["html"] = result.html_path;
    out["png"] = result.png_paths;
    out["verdict"] = result.verdict.level;
    out["headline"] = result.verdict.headline;
    std::cout << out.dump(2) << "\n";
  } else {
    if (!result.html_path.empty()) std::cout << result.html_path << "\n";
    for (const std::string& png : result.png_paths) std::cout << png << "\n";
    std::cout << result.verdict.headline << "\n";
  }
  return 0;
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "report", "Write report.html (3D replay, plots) and plots/*.png for a run directory");
  // Not ->required(): a missing DIR is bad input like any other (exit 2, one line), not CLI11's
  // 106.
  command->add_option("dir", options->dir, "A run directory (summary.json and the CSV logs)");
  command->add_flag("--json", options->json, "Print the written paths as JSON");
  command->add_flag("--no-png", options->no_png, "Skip the PNGs (no gnuplot needed)");
  command->add_flag("--no-html", options->no_html, "Skip report.html");
  command->add_option("--snapshots", options->snapshots, "Instants in plots/snapshots.png")
      ->check(CLI::Range(1, 30));
  command->add_option("--rate", options->rate_hz, "Replay frames per second of motion")
      ->check(FiniteRange(1.0, 1000.0));
  command->callback([options]() {
    if (options->dir.empty()) {
      std::cerr << "caper report: missing DIR (usage: caper report DIR; see --help)\n";
      throw CLI::RuntimeError(2);
    }
    try {
      Run(*options);
    } catch (const report::ReportInputError& e) {
      std::string message = e.what();
      std::replace(message.begin(), message.end(), '\n', ' ');
      std::cerr << "caper report: " << message << "\n";
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::string message = e.what();
      std::replace(message.begin(), message.end(), '\n', ' ');
      std::cerr << "caper report: " << message << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace caper::cli
