#pragma once

#include <CLI/CLI.hpp>

namespace caper::cli {

/// The check of `--dt` (run, optimize, ablate, robust): 0, the task's knot steps, or one step for
/// every phase in [0.002, 0.05] s (the task file's full_body.dt range).
CLI::Validator KnotStepValidator();

/// A finite number in [lo, hi]. (CLI11's PositiveNumber and Range let NaN through: every
/// comparison with it is false.)
CLI::Validator FiniteRange(double lo, double hi);

}  // namespace caper::cli
