#include "optimization/srb_timing/solve_srb_timing.h"

#include <algorithm>
#include <cmath>

#include "framework/math/so3.h"
#include "optimization/nlp/ipopt_solver.h"
#include "optimization/srb_timing/srb_transcription.h"

namespace caper::opt {

SrbPlan SolveSrbTiming(const JumpTask& task, const SrbTimingOptions& options) {
  SrbTranscription transcription(task, options);
  Program& program = transcription.program();
  SolverOptions solver = options.solver;
  solver.hessian = options.hessian;
  const SolverResult result = options.backend ? options.backend->Solve(program, solver)
                                              : IpoptSolver().Solve(program, solver);

  SrbPlan plan;
  plan.task_name = task.name;
  plan.feet = task.feet;
  for (const ContactPhase& phase : task.phases) {
    plan.phase_names.push_back(phase.name);
    plan.stance_feet.push_back(phase.stance_feet);
  }
  const Eigen::VectorXd& x =
      result.x.size() == program.num_variables() ? result.x : program.InitialValues();
  plan.durations = transcription.Durations(x);
  double start = 0.0;
  for (double d : plan.durations) {
    plan.phase_start_times.push_back(start);
    start += d;
  }
  plan.knots = transcription.Extract(x);
  SrbPlan::Resample(plan.knots, options.model.mass(), options.model.gravity(),
                    options.sample_rate_hz, plan);

  SrbSolveReport& report = plan.report;
  report.status = result.status;
  report.backend_status = result.backend_status;
  report.iterations = result.iterations;
  report.solve_time_s = result.wall_time_s;
  report.objective = result.objective;
  report.max_constraint_violation = result.max_constraint_violation;
  report.exact_hessian = options.hessian != HessianMode::kLimitedMemory;
  report.taylor_exponential = transcription.taylor();
  report.num_variables = program.num_variables();
  report.num_constraints = program.num_constraints();
  report.num_intervals = transcription.num_intervals();

  // SO(3) check: every knot against its allowed drift (see SrbSolveReport::so3_error_bound).
  constexpr double kSlack = 1e-6;
  const std::vector<double> angles = transcription.StepAngles(x);
  double drift = 0.0;
  bool ok = true;
  report.max_so3_error = 0.0;
  report.so3_error_bound = kSlack;
  for (size_t k = 0; k < plan.knots.rotation.size(); ++k) {
    const double error = math::OrthogonalityError(plan.knots.rotation[k]);
    const double bound = drift + kSlack;
    report.max_so3_error = std::max(report.max_so3_error, error);
    report.so3_error_bound = std::max(report.so3_error_bound, bound);
    if (!(error <= bound)) ok = false;
    if (transcription.taylor() && k < angles.size()) {
      const double delta = std::pow(angles[k], 6) / 72.0;
      drift = (1.0 + delta) * drift + delta;
    }
  }
  report.so3_ok = ok;
  report.success = result.success && ok;
  return plan;
}

}  // namespace caper::opt
