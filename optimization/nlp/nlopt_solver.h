#pragma once

#include <nlopt.hpp>

#include "optimization/nlp/solver.h"

namespace caper::opt {

/// NLopt's gradient-based local algorithms (default SLSQP) for small problems: the constraint
/// Jacobian is handed over dense (m × n), so memory and time grow as m·n.
///
/// Constraint rows with lower == upper become equalities g = l; every other finite bound becomes
/// one inequality (g - u <= 0 or l - g <= 0); variable bounds are NLopt's box bounds. Common
/// options: tolerance -> ftol_rel and xtol_rel, constraint_tolerance -> the constraint
/// tolerances, max_iterations -> maxeval (NLopt counts objective evaluations, reported as
/// `iterations`), max_wall_time_s -> maxtime. Pass-through names: double_options ftol_rel,
/// ftol_abs, xtol_rel, xtol_abs, stopval, maxtime, initial_step; int_options maxeval,
/// vector_storage; no string options. The iteration callback runs after every gradient
/// evaluation. NLopt provides no multipliers: those fields stay empty. NLopt does not detect
/// infeasibility: a run that ends with violated constraints is reported kInfeasible. Variable
/// scales (VariableSet::scale) are ignored.
class NloptSolver final : public Solver {
 public:
  /// Throws std::invalid_argument if the algorithm is not a gradient-based local one that
  /// supports the constraints (LD_SLSQP, LD_MMA, LD_CCSAQ; the last two: inequalities only).
  explicit NloptSolver(nlopt::algorithm algorithm = nlopt::LD_SLSQP);

  /// Throws std::invalid_argument on an unknown option, a warm start of the wrong size, or
  /// equality constraints with an algorithm that does not support them.
  SolverResult Solve(Program& program, const SolverOptions& options) override;

 private:
  nlopt::algorithm algorithm_;
};

}  // namespace caper::opt
