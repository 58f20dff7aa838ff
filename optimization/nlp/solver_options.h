#pragma once

#include <functional>
#include <map>
#include <string>

#include "optimization/nlp/solver_result.h"

namespace caper::opt {

/// What a solver reports after each iteration.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
};

/// How the Lagrangian Hessian is obtained.
enum class HessianMode {
  kAuto,           // exact when the Program provides it, else limited-memory
  kExact,          // exact; Solve throws std::invalid_argument if the Program lacks it
  kLimitedMemory,  // the back end's quasi-Newton approximation (Ipopt L-BFGS)
};

/// Ipopt's linear solver for its KKT systems; both are MUMPS 5.5 (sequential; the ordering is
/// the pass-through mumps_pivot_order, automatic by default, AMD in the full-body options),
/// called differently.
enum class IpoptLinearSolver {
  /// Through Ipopt's MA57 interface onto MUMPS (optimization/linear_solver/mumps_ma57_adapter.h):
  /// every column of a multi-column solve in one MUMPS call, which the L-BFGS update's columns
  /// need: the same iterations in about a quarter less time (benchmarks/RESULTS.md, "MUMPS
  /// through Ipopt's MA57 interface").
  kMumpsAllColumns,
  /// Ipopt's own MUMPS interface: one MUMPS call per column.
  kMumpsOneColumn,
};

/// Options common to the back ends. Back-end specific options are passed through by name
/// (Ipopt option names for IpoptSolver; see NloptSolver for the names it knows); they override
/// the common fields. An unknown or ill-typed name makes Solve throw std::invalid_argument.
struct SolverOptions {
  double tolerance = 1e-8;             // convergence tolerance (Ipopt `tol`, NLopt ftol/xtol)
  double constraint_tolerance = 1e-6;  // allowed violation for `success`
  int max_iterations = 3000;           // Ipopt iterations; NLopt objective evaluations
  double max_wall_time_s = 0.0;        // 0: no limit
  int print_level = 0;                 // Ipopt print_level (0: silent)
  HessianMode hessian = HessianMode::kAuto;
  /// Start from this previous result (x and, for Ipopt, all multipliers) instead of the
  /// Program's initial guess. Sizes must match the Program. Not owned.
  const SolverResult* warm_start = nullptr;
  /// Called after each iteration; return false to stop (status kUserStop).
  std::function<bool(const IterationInfo&)> iteration_callback;
  /// Ipopt: run the process's OpenBLAS (MUMPS's BLAS) on one thread (openblas_set_num_threads,
  /// when the loaded BLAS is OpenBLAS). MUMPS's fronts are small on these banded problems, and
  /// OpenBLAS's second thread mostly spins between calls: one thread solves as fast and leaves
  /// the other core to a second solve or test beside it (benchmarks/RESULTS.md, "The pipeline in
  /// closed loop", "One BLAS thread").
  bool single_threaded_blas = true;
  /// Ipopt: how MUMPS is called. A pass-through `linear_solver` wins. With kMumpsAllColumns the
  /// pass-through options mumps_pivot_order, mumps_scaling, mumps_permuting_scaling,
  /// mumps_mem_percent, mumps_pivtol and mumps_pivtolmax keep their meaning.
  IpoptLinearSolver linear_solver = IpoptLinearSolver::kMumpsAllColumns;
  /// Threads the Program evaluates its blocks on (Program::SetEvaluationThreads; 0: one per
  /// core). The linear algebra stays on the calling thread.
  int evaluation_threads = 1;
  /// Ipopt: keep the memory each factorization frees for the next (HeapRetentionScope, for the
  /// solve), which spares every factorization the kernel's fresh zeroed pages.
  bool retain_factorization_memory = true;

  std::map<std::string, std::string> string_options;
  std::map<std::string, int> int_options;
  std::map<std::string, double> double_options;
};

}  // namespace caper::opt
