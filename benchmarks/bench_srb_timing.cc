// SRB contact-timing optimization (problem (2)) on the shipped tasks: solve time, Ipopt iterations
// and time per iteration, with the exact Hessian and with Ipopt's limited-memory approximation.
// Prints a Markdown table (the one in RESULTS.md, "SRB timing"). A plain timing program: each
// solve is run once (they take seconds), capped at --cap seconds of CPU time.
//
//   bench_srb_timing [--cap SECONDS] [--exact-only] [TASK...]

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"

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

}  // namespace

int main(int argc, char** argv) {
  double cap = 60.0;
  bool exact_only = false;
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--cap" && i + 1 < argc) {
      cap = std::atof(argv[++i]);
    } else if (arg == "--exact-only") {
      exact_only = true;
    } else {
      tasks.push_back(arg);
    }
  }
  if (tasks.empty()) tasks = caper::opt::BuiltinTaskNames();
  std::printf(
      "| task | Hessian | status | iterations | solve time (s) | ms / iteration | "
      "T_i (10 ms) | max viol. | max SO(3) err. |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : tasks) {
    const caper::opt::JumpTask task = caper::opt::LoadTask(name);
    for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
      if (exact_only && mode != HessianMode::kExact) continue;
      caper::opt::SrbTimingOptions options;
      options.hessian = mode;
      options.solver.max_wall_time_s = cap;
      const caper::opt::SrbPlan plan = caper::opt::SolveSrbTiming(task, options);
      const auto& r = plan.report;
      std::printf("| %s | %s | %s | %d | %.2f | %.1f | %s | %.1e | %.1e |\n", name.c_str(),
                  mode == HessianMode::kExact ? "exact" : "L-BFGS",
                  plan.ok() ? "solved" : r.backend_status.c_str(), r.iterations, r.solve_time_s,
                  r.iterations > 0 ? 1e3 * r.solve_time_s / r.iterations : 0.0,
                  Timings(plan).c_str(), r.max_constraint_violation, r.max_so3_error);
      std::fflush(stdout);
    }
  }
  return 0;
}
