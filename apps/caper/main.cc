// caper: the command-line tool. Subcommands register themselves with Add<Name>Command(app).
// Bad input, in a subcommand or on the command line, prints one line on stderr and exits with
// code 2.

#include <csignal>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/caper/ablate_command.h"
#include "apps/caper/model_command.h"
#include "apps/caper/plan_command.h"
#include "apps/caper/report_command.h"
#include "apps/caper/robust_command.h"
#include "apps/caper/run_command.h"
#include "apps/caper/tasks_command.h"
#include "framework/common/interruption.h"

namespace {

// After SIGINT or SIGTERM the command has stopped its solve or simulation and written what it
// had (atomically): say so, and exit as the shell expects of a signal, 128 + its number.
int Interrupted(int code) {
  const int signal_number = caper::StopSignal();
  if (signal_number == 0) return code;
  std::cerr << "caper: interrupted by " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM")
            << "; the solve or simulation stopped there, and every file written is complete\n";
  return 128 + signal_number;
}

}  // namespace

int main(int argc, char** argv) {
  caper::InstallStopHandlers();
  CLI::App app{"caper: contact-timing and trajectory optimization for 3D jumping"};
  app.require_subcommand(1);
  caper::cli::AddModelCommand(app);
  caper::cli::AddTasksCommand(app);
  caper::cli::AddPlanCommand(app);
  caper::cli::AddOptimizeCommand(app);
  caper::cli::AddRunCommand(app);
  caper::cli::AddSimulateCommand(app);
  caper::cli::AddReportCommand(app);
  caper::cli::AddAblateCommand(app);
  caper::cli::AddRobustCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return Interrupted(e.get_exit_code());  // a subcommand's exit code (it printed its line)
  } catch (const CLI::Error& e) {
    // --help prints and exits 0; a bad argument is bad input like any other: one line, code 2.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "caper: " << e.what() << "\n";
    return 2;
  }
  return Interrupted(0);
}
