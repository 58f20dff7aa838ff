// The full-body optimization (problem (5)) on the shipped tasks, referenced from their SRB plans:
// solve time split into constraint derivatives, constraint values and the rest (Ipopt's linear
// algebra, L-BFGS, costs), iterations, time per iteration, peak torque and joint speed. Prints a
// Markdown table (RESULTS.md, "Full-body TO"). A plain timing program: each solve runs once.
//
//   bench_full_body [--dt SECONDS] [--cap SECONDS] [--max-iterations N] [--ipopt NAME=VALUE]
//                   [--ipopt-int NAME=VALUE] [--ipopt-str NAME=VALUE]
//                   [--guess leg_ik|leg_ik_joints|final_joints] [--verbose] [TASK...]
//
// --guess: FullBodyOptions::initial_guess (leg_ik: kLegInverseKinematics, leg_ik_joints: the same
// with initial_forces_from_reference off, final_joints: kFinalJoints; default: the options').

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "models/a1/a1_parameters.h"
#include "optimization/full_body/solve_full_body.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"

int main(int argc, char** argv) {
  caper::opt::FullBodyOptions options;
  options.solver.max_wall_time_s = 300.0;
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--dt" && i + 1 < argc) {
      options.dt = std::atof(argv[++i]);
    } else if (arg == "--cap" && i + 1 < argc) {
      options.solver.max_wall_time_s = std::atof(argv[++i]);
    } else if (arg == "--max-iterations" && i + 1 < argc) {
      options.solver.max_iterations = std::atoi(argv[++i]);
    } else if (arg == "--ipopt" && i + 1 < argc) {  // NAME=VALUE, a numeric Ipopt option
      const std::string option = argv[++i];
      const size_t eq = option.find('=');
      options.solver.double_options[option.substr(0, eq)] = std::atof(option.c_str() + eq + 1);
    } else if (arg == "--ipopt-int" && i + 1 < argc) {
      const std::string option = argv[++i];
      const size_t eq = option.find('=');
      options.solver.int_options[option.substr(0, eq)] = std::atoi(option.c_str() + eq + 1);
    } else if (arg == "--ipopt-str" && i + 1 < argc) {
      const std::string option = argv[++i];
      const size_t eq = option.find('=');
      options.solver.string_options[option.substr(0, eq)] = option.substr(eq + 1);
    } else if (arg == "--guess" && i + 1 < argc) {
      const std::string guess = argv[++i];
      if (guess == "leg_ik") {
        options.initial_guess = caper::opt::FullBodyInitialGuess::kLegInverseKinematics;
      } else if (guess == "leg_ik_joints") {
        options.initial_guess = caper::opt::FullBodyInitialGuess::kLegInverseKinematics;
        options.initial_forces_from_reference = false;
      } else if (guess == "final_joints") {
        options.initial_guess = caper::opt::FullBodyInitialGuess::kFinalJoints;
      } else {
        std::fprintf(stderr,
                     "bench_full_body: --guess must be leg_ik, leg_ik_joints or final_joints\n");
        return 2;
      }
    } else if (arg == "--verbose") {
      options.solver.print_level = 5;
    } else {
      tasks.push_back(arg);
    }
  }
  if (tasks.empty()) tasks = caper::opt::BuiltinTaskNames();
  std::printf(
      "| task | SRB | knots | status | iterations | solve (s) | Jacobians (s) | values (s) | "
      "rest (s) | ms / it. | CPU (s) | objective | max violation | max |τ| (N·m) | "
      "max |q̇| (rad/s) | max dyn. residual |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const caper::a1::A1Parameters a1;
  for (const std::string& name : tasks) {
    const caper::opt::JumpTask task = caper::opt::LoadTask(name);
    const caper::opt::SrbPlan srb = caper::opt::SolveSrbTiming(task);
    if (!srb.ok()) {
      std::printf("| %s | %s | | | | | | | | | | | | | | |\n", name.c_str(),
                  srb.report.backend_status.c_str());
      std::fflush(stdout);
      continue;
    }
    // Process CPU time next to the wall time: on the shared machine the wall time depends on the
    // load of others' builds.
    const std::clock_t cpu_start = std::clock();
    const caper::opt::FullBodyResult r = caper::opt::SolveFullBody(
        task, caper::opt::FullBodyReference::FromSrbPlan(srb, a1.foot_radius), options);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double wall = r.solver.wall_time_s;
    const double rest = wall - r.evaluation.derivative_s - r.evaluation.value_s;
    const auto& plan = r.plan;
    std::printf(
        "| %s | ok | %d | %s | %d | %.1f | %.1f | %.1f | %.1f | %.0f | %.1f | %.7g | %.1e | %.1f | "
        "%.1f | %.1e |\n",
        name.c_str(), r.num_knots, r.ok() ? "ok" : r.solver.backend_status.c_str(),
        r.solver.iterations, wall, r.evaluation.derivative_s, r.evaluation.value_s, rest,
        r.solver.iterations > 0 ? 1e3 * wall / r.solver.iterations : 0.0, cpu, r.solver.objective,
        r.solver.max_constraint_violation, plan.joint_torques.cwiseAbs().maxCoeff(),
        plan.v.bottomRows(plan.num_joints()).cwiseAbs().maxCoeff(), r.max_dynamics_residual);
    std::fflush(stdout);
  }
  return 0;
}
