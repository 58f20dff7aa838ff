#pragma once

#include <string>

#include "models/multibody/model.h"
#include "optimization/full_body/full_body_options.h"
#include "optimization/full_body/full_body_reference.h"
#include "optimization/full_body/joint_plan.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/nlp/evaluation_stats.h"
#include "optimization/nlp/solver_result.h"

namespace caper::opt {

/// The outcome of the full-body optimization. A failed solve is returned as such: `solver`
/// carries Ipopt's status, and `plan` is the last iterate's (do not track it unless ok()).
struct FullBodyResult {
  JointPlan plan;
  SolverResult solver;
  int num_knots = 0;
  int num_variables = 0;
  int num_constraints = 0;
  std::vector<int> phase_knots;  // N_i
  /// Worst residual of (4) and of q_{k+1} = q_k ⊕ v_{k+1} dt, recomputed from the plan.
  double max_dynamics_residual = 0.0;
  /// Wall time in the program's evaluations (values vs first derivatives vs Hessians) during
  /// the solve; the rest of solver.wall_time_s is Ipopt's linear algebra and L-BFGS.
  EvaluationStats evaluation;
  double build_time_s = 0.0;

  bool ok() const { return solver.success; }
};

/// JointPlan of a solution vector x of the transcription that `result` was solved with.
/// (Kept as the brief's entry point name; equivalent to FullBodyTranscription::PlanFromSolution.)
class FullBodyTranscription;
JointPlan FullBodyPlanFromSolution(const FullBodyTranscription& transcription,
                                   const Eigen::VectorXd& x);

/// Problem (5) for `task` on `model`, referenced and initialized from `reference`, solved with
/// Ipopt. Throws std::invalid_argument on an inconsistent task or reference (see
/// FullBodyTranscription).
FullBodyResult SolveFullBody(const multibody::Model& model, const JumpTask& task,
                             const FullBodyReference& reference, const FullBodyOptions& options);
/// The same on the A1 model (data/robots/a1/a1.urdf, floating base).
FullBodyResult SolveFullBody(const JumpTask& task, const FullBodyReference& reference,
                             const FullBodyOptions& options);

}  // namespace caper::opt
