// SRB contact-timing optimization (problem (2)) on the shipped tasks: solve time (Ipopt's wall time
// and the process CPU time, which differ on a loaded machine), Ipopt iterations and CPU time per
// iteration, with the exact Hessian and with Ipopt's limited-memory approximation.
// Prints a Markdown table (the one in RESULTS.md, "SRB timing"). A plain timing program: each
// solve is run once (they take seconds), capped at --cap seconds of CPU time.
//
//   bench_srb_timing [--cap SECONDS] [--exact-only] [--knot-scale S] [--per-knot-force] [TASK...]
//   bench_srb_timing --diagnose TASK   (per block: worst violation at the last iterate)

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "benchmarks/guarded_main.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/nlp/ipopt_solver.h"
#include "optimization/srb_timing/solve_srb_timing.h"
#include "optimization/srb_timing/srb_transcription.h"

namespace {

using caper::opt::HessianMode;

std::string Timings(const caper::opt::SrbPlan& plan) {
  std::string out;
  for (double d : plan.durations) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%s%.0f", out.empty() ? "" : ", ", d * 100.0);
    out += buffer;
  }
  return out;
}

// Solves `name` and prints, per constraint block and variable set, the worst violation at the
// last iterate and where it is (row, or variable index): what an infeasible solve is short of.
int Diagnose(const std::string& name, const caper::opt::SrbTimingOptions& options) {
  const caper::opt::JumpTask task = caper::opt::LoadTask(name);
  caper::opt::SrbTranscription transcription(task, options);
  caper::opt::Program& program = transcription.program();
  caper::opt::SolverOptions solver = options.solver;
  solver.hessian = options.hessian;
  const caper::opt::SolverResult result = caper::opt::IpoptSolver().Solve(program, solver);
  std::printf("%s: %s, %d iterations, %.2f s, violation %.3g\n", name.c_str(),
              result.backend_status.c_str(), result.iterations, result.wall_time_s,
              result.max_constraint_violation);
  const Eigen::VectorXd& x = result.x;
  std::printf("T_i:");
  for (double d : transcription.Durations(x)) std::printf(" %.3f", d);
  std::printf("\n| block | rows | worst violation | at row |\n|---|---|---|---|\n");
  for (const auto& set : program.constraint_sets()) {
    Eigen::VectorXd g(set->size());
    set->Evaluate(program.LocalValues(*set, x), g);
    double worst = 0.0;
    int at = -1;
    for (int r = 0; r < set->size(); ++r) {
      const double v = std::max(set->lower()[r] - g[r], g[r] - set->upper()[r]);
      if (v > worst) {
        worst = v;
        at = r;
      }
    }
    std::printf("| %s | %d | %.3g | %d |\n", set->name().c_str(), set->size(), worst, at);
  }
  for (const auto& set : program.variable_sets()) {
    const Eigen::VectorXd v = program.Values(x, set->name());
    double worst = 0.0;
    int at = -1;
    for (int i = 0; i < set->size(); ++i) {
      const double e = std::max(set->lower()[i] - v[i], v[i] - set->upper()[i]);
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (worst > 0.0)
      std::printf("| var %s | %d | %.3g | %d |\n", set->name().c_str(), set->size(), worst, at);
  }
  // Per knot: the solution's and the initial guess's COM (the guess decides the terrain below).
  const caper::opt::SrbKnotTrajectory knots = transcription.Extract(x);
  const caper::opt::SrbKnotTrajectory guess = transcription.Extract(program.InitialValues());
  std::printf("| knot | phase | t (s) | p | guess p |\n|---|---|---|---|---|\n");
  for (int k = 0; k <= knots.num_intervals(); ++k) {
    const Eigen::Vector3d p = knots.position.col(k), q = guess.position.col(k);
    std::printf("| %d | %d | %.3f | %.3f %.3f %.3f | %.3f %.3f %.3f |\n", k,
                knots.interval_phase[std::min(k, knots.num_intervals() - 1)], knots.times[k], p.x(),
                p.y(), p.z(), q.x(), q.y(), q.z());
  }
  return result.success ? 0 : 1;
}

}  // namespace

int Run(int argc, char** argv) {
  double cap = 60.0;
  bool exact_only = false;
  caper::opt::SrbTimingOptions base;
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--cap" && i + 1 < argc) {
      cap = std::atof(argv[++i]);
    } else if (arg == "--exact-only") {
      exact_only = true;
    } else if (arg == "--knot-scale" && i + 1 < argc) {
      base.knot_scale = std::atof(argv[++i]);
    } else if (arg == "--per-knot-force") {
      base.force_cost_per_second = false;
    } else if (arg == "--diagnose" && i + 1 < argc) {
      return Diagnose(argv[++i], base);
    } else {
      tasks.push_back(arg);
    }
  }
  if (tasks.empty()) tasks = caper::opt::BuiltinTaskNames();
  std::printf(
      "| task | Hessian | status | iterations | solve time (s) | CPU (s) | ms / iteration | "
      "T_i (10 ms) | max viol. | max SO(3) err. |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : tasks) {
    const caper::opt::JumpTask task = caper::opt::LoadTask(name);
    for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
      if (exact_only && mode != HessianMode::kExact) continue;
      caper::opt::SrbTimingOptions options = base;
      options.hessian = mode;
      options.solver.max_wall_time_s = cap;
      // Process CPU time beside Ipopt's wall time: on a shared, loaded machine the two differ.
      const std::clock_t cpu_start = std::clock();
      const caper::opt::SrbPlan plan = caper::opt::SolveSrbTiming(task, options);
      const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      const auto& r = plan.report;
      std::printf("| %s | %s | %s | %d | %.2f | %.2f | %.1f | %s | %.1e | %.1e |\n", name.c_str(),
                  mode == HessianMode::kExact ? "exact" : "L-BFGS",
                  plan.ok() ? "solved" : r.backend_status.c_str(), r.iterations, r.solve_time_s,
                  cpu, r.iterations > 0 ? 1e3 * cpu / r.iterations : 0.0, Timings(plan).c_str(),
                  r.max_constraint_violation, r.max_so3_error);
      std::fflush(stdout);
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  return caper::bench::GuardedMain("bench_srb_timing", Run, argc, argv);
}
