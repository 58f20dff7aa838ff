#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// `caper ablate timing|model|landing|integrator|solver|plant [TASK] --out DIR`: one of the
/// ablations (apps/ablation/ablation.h: the Fig. 2 pipeline with one block swapped), written
/// to DIR/ablation.json and DIR/ablation.md and printed as a Markdown table. Ablations that run
/// on given plans (landing, integrator, plant) plan the task once into DIR/plan (cached like
/// `caper run`'s); `timing` solves the SRB problem for the optimal timings and reports every
/// variant's full-body solve, the optimal one included, as a row. Exit 0 when the table was
/// written, 1 when planning the standard jump failed (the SRB problem for `timing`), 2 for bad
/// input (one line naming the argument).
void AddAblateCommand(CLI::App& app);

}  // namespace caper::cli
