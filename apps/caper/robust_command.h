#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper robust TASK --trials N [--seed S] [--jobs J] [--perturbations FILE] [--out DIR]
/// [--json]`: plans TASK once into DIR/plan (cached like `caper run`'s), then runs N closed-loop
/// trials, each a seeded random draw of the perturbations (apps/robust/perturbations.h: the
/// defaults, or FILE's), on J threads; writes DIR/robust.json, DIR/trials.csv, DIR/worst (the
/// worst trial's run folder and report) and DIR/report.html. Exit 0 when every trial ran
/// (whatever the success rate), 1 if the plan fails or a trial could not run, 2 for bad input
/// (one line naming the file and key, or the option).
void AddRobustCommand(CLI::App& app);

}  // namespace caper::cli
