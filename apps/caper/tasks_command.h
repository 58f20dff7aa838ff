#pragma once

// `caper tasks [--json]`: the built-in jump tasks (data/tasks/*.yaml), one per line as
// `name  description`; with --json a JSON array of {name, description, path}. A task file that
// does not load is bad input: one line `caper tasks: <file>:<line>: <what>` on stderr, exit code 2.

#include <CLI/CLI.hpp>

namespace caper::cli {

void AddTasksCommand(CLI::App& app);

}  // namespace caper::cli
