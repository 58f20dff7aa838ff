#pragma once

#include "optimization/nlp/program.h"
#include "optimization/nlp/solver_options.h"
#include "optimization/nlp/solver_result.h"

namespace caper::opt {

/// A back end that solves a Program. Solve() builds the program (Program::Build), runs the back
/// end and always returns a result; it throws std::invalid_argument only for bad input (unknown
/// options, a warm start of the wrong size, HessianMode::kExact without Hessians).
class Solver {
 public:
  virtual ~Solver() = default;
  virtual SolverResult Solve(Program& program, const SolverOptions& options) = 0;
};

}  // namespace caper::opt
