// The full-body optimization (problem (5)) on the shipped tasks, referenced from their SRB plans:
// solve time split into first derivatives, Hessians and values (constraints and costs) and the
// rest (Ipopt's linear algebra, L-BFGS), iterations, time per iteration, peak torque and
// joint speed. Prints a Markdown table (RESULTS.md, "full-body TO"). A plain timing program: each
// solve runs once.
//
//   bench_full_body [--dt SECONDS] [--cap SECONDS] [--max-iterations N] [--ipopt NAME=VALUE]
//                   [--ipopt-int NAME=VALUE] [--ipopt-str NAME=VALUE]
//                   [--scales Q,V,TAU,F] [--guess leg_ik|leg_ik_joints|final_joints]
//                   [--exact-hessian|--lbfgs] [--threads N] [--no-heap-retention]
//                   [--block-times] [--verbose] [TASK...]
//
// --threads: the threads the program's blocks are evaluated on (SolverOptions::
// evaluation_threads; 0 one per core; default: the options').
// --no-heap-retention: SolverOptions::retain_factorization_memory off.
// --exact-hessian / --lbfgs: FullBodyOptions::exact_hessian on / off (default: the options').
// --block-times: no solve; per block of the exact-Hessian transcription, the time of one
// Jacobian (gradient) and one Hessian evaluation at the initial guess (λ = 1, mean of 5).
// --scales: FullBodyOptions::variable_scales (configuration, velocity, torque, force).
// --guess: FullBodyOptions::initial_guess (leg_ik: kLegInverseKinematics, leg_ik_joints: the same
// with initial_forces_from_reference off, final_joints: kFinalJoints; default: the options').

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "benchmarks/guarded_main.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/full_body/full_body_transcription.h"
#include "optimization/full_body/solve_full_body.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "optimization/srb_timing/solve_srb_timing.h"

namespace {

// Mean seconds of `f` over 5 calls.
template <class F>
double Time(const F& f) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 5; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 5.0;
}

// --block-times: each block's Jacobian and Hessian cost at the initial guess, exact Hessians on.
void PrintBlockTimes(const caper::opt::JumpTask& task, const caper::opt::FullBodyReference& ref,
                     caper::opt::FullBodyOptions options) {
  options.exact_hessian = true;
  options.base_dynamics =
      caper::opt::FullBodyBaseDynamics::kNewtonEuler;  // no Hessian of the momentum rows
  options.task_transcription = false;
  caper::multibody::UrdfOptions urdf;
  urdf.floating_base = true;
  const caper::multibody::Model model =
      caper::multibody::ModelFromUrdfFile(caper::a1::A1UrdfPath(), urdf);
  caper::opt::FullBodyTranscription t(model, task, ref, options);
  caper::opt::Program& program = t.program();
  program.Build();
  const Eigen::VectorXd x = program.InitialValues();
  std::printf("\n%s (%d knots): Hessian nonzeros %zu, Jacobian nonzeros %zu\n\n", task.name.c_str(),
              t.num_knots(), program.hessian_pattern().size(), program.jacobian_pattern().size());
  std::printf(
      "| block | rows | Hessian entries | Jacobian (ms) | Hessian (ms) |\n|---|---|---|---|---|\n");
  for (const auto& set : program.constraint_sets()) {
    const Eigen::VectorXd local = program.LocalValues(*set, x);
    const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(set->size());
    Eigen::VectorXd jacobian(static_cast<Eigen::Index>(set->JacobianPattern().size()));
    Eigen::VectorXd hessian(static_cast<Eigen::Index>(set->HessianPattern().size()));
    const double tj = Time([&] { set->EvaluateJacobian(local, jacobian); });
    const double th = Time([&] { set->EvaluateHessian(local, lambda, hessian); });
    std::printf("| %s | %d | %ld | %.2f | %.2f |\n", set->name().c_str(), set->size(),
                static_cast<long>(hessian.size()), 1e3 * tj, 1e3 * th);
  }
  for (const auto& term : program.cost_terms()) {
    const Eigen::VectorXd local = program.LocalValues(*term, x);
    Eigen::VectorXd gradient(local.size());
    Eigen::VectorXd hessian(static_cast<Eigen::Index>(term->HessianPattern().size()));
    const double tj = Time([&] { term->EvaluateGradient(local, gradient); });
    const double th = Time([&] { term->EvaluateHessian(local, 1.0, hessian); });
    std::printf("| %s (cost) | 1 | %ld | %.2f | %.2f |\n", term->name().c_str(),
                static_cast<long>(hessian.size()), 1e3 * tj, 1e3 * th);
  }
  std::fflush(stdout);
}

}  // namespace

int Run(int argc, char** argv) {
  caper::opt::FullBodyOptions options;
  bool block_times = false;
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
    } else if (arg == "--scales" && i + 1 < argc) {  // CONFIGURATION,VELOCITY,TORQUE,FORCE
      caper::opt::FullBodyVariableScales& s = options.variable_scales;
      if (std::sscanf(argv[++i], "%lf,%lf,%lf,%lf", &s.configuration, &s.velocity, &s.torque,
                      &s.force) != 4) {
        std::fprintf(stderr, "bench_full_body: --scales needs four numbers, e.g. 1,10,10,100\n");
        return 2;
      }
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
    } else if (arg == "--exact-hessian") {
      options.exact_hessian = true;
      options.base_dynamics =
          caper::opt::FullBodyBaseDynamics::kNewtonEuler;  // no Hessian of the momentum rows
      options.task_transcription = false;
    } else if (arg == "--threads" && i + 1 < argc) {
      options.solver.evaluation_threads = std::atoi(argv[++i]);
    } else if (arg == "--no-heap-retention") {
      options.solver.retain_factorization_memory = false;
    } else if (arg == "--lbfgs") {
      options.exact_hessian = false;
    } else if (arg == "--block-times") {
      block_times = true;
    } else if (arg == "--verbose") {
      options.solver.print_level = 5;
    } else {
      tasks.push_back(arg);
    }
  }
  if (tasks.empty()) tasks = caper::opt::BuiltinTaskNames();
  if (block_times) {
    const caper::a1::A1Parameters a1;
    for (const std::string& name : tasks) {
      const caper::opt::JumpTask task = caper::opt::LoadTask(name);
      const caper::opt::SrbPlan srb = caper::opt::SolveSrbTiming(task);
      if (!srb.ok()) {
        std::printf("%s: SRB %s\n", name.c_str(), srb.report.backend_status.c_str());
        continue;
      }
      PrintBlockTimes(task, caper::opt::FullBodyReference::FromSrbPlan(srb, a1.foot_radius),
                      options);
    }
    return 0;
  }
  std::printf(
      "| task | Hessian | SRB | knots | status | iterations | solve (s) | Jacobians (s) | "
      "Hessians (s) | values (s) | rest (s) | ms / it. | CPU (s) | objective | max violation | "
      "max |τ| (N·m) | max |q̇| (rad/s) | max dyn. residual |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char* hessian = options.exact_hessian ? "exact" : "L-BFGS";
  const caper::a1::A1Parameters a1;
  for (const std::string& name : tasks) {
    const caper::opt::JumpTask task = caper::opt::LoadTask(name);
    const caper::opt::SrbPlan srb = caper::opt::SolveSrbTiming(task);
    if (!srb.ok()) {
      std::printf("| %s | %s | %s | | | | | | | | | | | | | | | |\n", name.c_str(), hessian,
                  srb.report.backend_status.c_str());
      std::fflush(stdout);
      continue;
    }
    // Process CPU time next to the wall time: on a shared machine the wall time depends on what
    // else runs.
    const std::clock_t cpu_start = std::clock();
    const caper::opt::FullBodyResult r = caper::opt::SolveFullBody(
        task, caper::opt::FullBodyReference::FromSrbPlan(srb, a1.foot_radius), options);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double wall = r.solver.wall_time_s;
    const double rest =
        wall - r.evaluation.derivative_s - r.evaluation.hessian_s - r.evaluation.value_s;
    const auto& plan = r.plan;
    std::printf(
        "| %s | %s | ok | %d | %s | %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f | %.1f | %.7g | "
        "%.1e | %.1f | %.1f | %.1e |\n",
        name.c_str(), hessian, r.num_knots, r.ok() ? "ok" : r.solver.backend_status.c_str(),
        r.solver.iterations, wall, r.evaluation.derivative_s, r.evaluation.hessian_s,
        r.evaluation.value_s, rest,
        r.solver.iterations > 0 ? 1e3 * wall / r.solver.iterations : 0.0, cpu, r.solver.objective,
        r.solver.max_constraint_violation, plan.joint_torques.cwiseAbs().maxCoeff(),
        plan.v.bottomRows(plan.num_joints()).cwiseAbs().maxCoeff(), r.max_dynamics_residual);
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  return caper::bench::GuardedMain("bench_full_body", Run, argc, argv);
}
