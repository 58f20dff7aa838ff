#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper run TASK [--out DIR] [--json] [--dt S] [--knot-scale K] [--no-cache]`: the whole
/// pipeline of Fig. 2 (both optimizations, then the closed loop on the A1 plant), writing the run
/// folder. Exit 0 when the jump succeeds, 1 when a solve or the landing fails, 2 on bad input.
void AddRunCommand(CLI::App& app);

/// `caper optimize TASK [--out DIR] [--json] [--dt S] [--knot-scale K] [--no-cache]`: both
/// optimizations, no simulation. Exit 1 if one fails.
void AddOptimizeCommand(CLI::App& app);

/// `caper simulate DIR [--json] [--mass-scale F] [--friction MU] [--integrator NAME]`: the closed
/// loop again on the plans saved in DIR (e.g. with another plant parameter); rewrites its logs and
/// summary. Exit 1 if the landing fails.
void AddSimulateCommand(CLI::App& app);

}  // namespace caper::cli
