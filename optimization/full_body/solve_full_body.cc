#include "optimization/full_body/solve_full_body.h"

#include <chrono>

#include "models/a1/a1_parameters.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/full_body/full_body_transcription.h"
#include "optimization/nlp/ipopt_solver.h"

namespace caper::opt {

JointPlan FullBodyPlanFromSolution(const FullBodyTranscription& transcription,
                                   const Eigen::VectorXd& x) {
  return transcription.PlanFromSolution(x);
}

FullBodyResult SolveFullBody(const multibody::Model& model, const JumpTask& task,
                             const FullBodyReference& reference, const FullBodyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FullBodyTranscription transcription(model, task, reference, options);
  Program& program = transcription.program();
  program.Build();
  FullBodyResult result;
  result.build_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.num_knots = transcription.num_knots();
  result.num_variables = program.num_variables();
  result.num_constraints = program.num_constraints();
  result.phase_knots = transcription.phase_knots();
  SolverOptions solver_options = options.solver;
  solver_options.hessian =
      options.exact_hessian ? HessianMode::kExact : HessianMode::kLimitedMemory;
  IpoptSolver solver;
  result.solver = solver.Solve(program, solver_options);
  result.evaluation = program.evaluation_stats();
  result.plan = transcription.PlanFromSolution(result.solver.x);
  result.max_dynamics_residual = transcription.MaxDynamicsResidual(result.solver.x);
  return result;
}

FullBodyResult SolveFullBody(const JumpTask& task, const FullBodyReference& reference,
                             const FullBodyOptions& options) {
  multibody::UrdfOptions urdf;
  urdf.floating_base = true;
  const multibody::Model model = multibody::ModelFromUrdfFile(a1::A1UrdfPath(), urdf);
  return SolveFullBody(model, task, reference, options);
}

}  // namespace caper::opt
