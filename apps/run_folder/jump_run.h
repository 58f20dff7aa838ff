#pragma once

// The stages `caper run`, `caper optimize` and `caper simulate` share: the Fig. 2 diagram with
// the run folder as its planners' cache, and the run folder's files (see DESIGN.md, "The user's
// surface": summary.json, task.yaml, srb_plan.json, joint_plan.json, and the 1 kHz CSV logs
// state, reference, torque, contact_forces and mode).

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "optimization/full_body/joint_plan.h"
#include "optimization/full_body/plan_physics.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/pipeline/jump_outcome_json.h"
#include "systems/pipeline/jump_simulation.h"

namespace caper::cli {

/// Runs a subcommand's body and maps its errors to exit codes: BadInput → 2, any other exception
/// → 1, each as one line "caper <command>: <message>" on stderr. Returns the body's exit code.
int RunGuarded(const char* command, const std::function<int()>& body);

/// Thrown for bad input (a missing or malformed file, an unknown task): exit code 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct JumpRunOptions {
  std::string out_dir;
  double dt = 0.0;          ///< full-body knot step (s); 0: the task's full_body.dt
  double knot_scale = 1.0;  ///< SRB knots per phase scaled (reduced problems)
  bool use_cache = true;    ///< reuse the folder's plans when their keys match (plan_key.h)
  bool progress = false;    ///< solver progress on one updating stderr line
  double full_body_max_wall_time_s = 600.0;
  JumpSimulationOptions simulation;
};

/// Both plans of a run, as the planner blocks made them (fresh or from the folder's cache).
struct JumpPlans {
  opt::SrbPlan srb;           ///< no samples if the SRB stage gave no plan
  opt::JointPlan joint_plan;  ///< no knots if the full-body stage did not run
  std::string failure;        ///< "" or the failed planner's message
  bool ok() const { return failure.empty(); }
  /// Both plans came from the cache (nothing was solved).
  bool from_cache() const { return srb.report.from_cache && joint_plan.report.from_cache; }
  bool full_body_ran() const { return joint_plan.num_knots() > 0; }
};

/// A run: its plans and, when simulated, the closed loop.
struct JumpRun {
  JumpPlans plans;
  std::optional<JumpSimulationResult> simulation;
};

/// The task named on the command line (built-in name or YAML path), as BadInput on failure.
opt::JumpTask LoadTaskOrThrow(const std::string& name_or_path);

/// Creates the folder (and parents) and locks it (LockRunDirectory). Throws BadInput naming it if
/// that fails.
void MakeRunDirectory(const std::string& dir);

/// One process writes a run folder at a time: an advisory lock (flock) on DIR/.caper.lock, held
/// until the process ends (the kernel drops it when a process dies, so it never goes stale). A
/// second process does not wait: it throws BadInput "DIR: another caper process is writing this
/// folder; ..." (exit 2). Locking again a folder this process holds does nothing.
void LockRunDirectory(const std::string& dir);

/// The simulation options of a run: options.simulation with the run's knot scale, knot step,
/// time limit and (with options.progress) the solvers' progress on one stderr line.
JumpSimulationOptions RunSimulationOptions(const JumpRunOptions& options);

/// Runs the Fig. 2 diagram for `task` (JumpSimulation) with the run folder as its planners' plan
/// cache (RunFolderPlanCache on options.out_dir): the SrbPlanner and FullBodyPlanner blocks plan,
/// or answer from the folder's plans when their keys match and options.use_cache; then, if
/// `simulate` and both solved, the closed loop. Writes task.yaml and the plans (srb_plan.json,
/// joint_plan.json, joint_plan.csv; a failed plan too) into the folder; the caller writes the
/// logs and the summary (WriteSimulationLogs, WriteSummary). A failed solve is returned in
/// plans.failure, not thrown; throws what the blocks throw otherwise.
JumpRun RunJump(const opt::JumpTask& task, const JumpRunOptions& options, bool simulate);

/// Reads the plans and the task of a run folder (for `caper simulate`). Throws BadInput naming the
/// file and key when something is missing or malformed.
JumpPlans LoadJumpPlans(const std::string& dir, opt::JumpTask* task);

/// Writes `dir`/joint_plan.csv: time, the configuration (x, y, z, qx, qy, qz, qw, joints) and the
/// `<joint>_tau` torques per knot (what the report draws when there is no simulation).
void WriteJointPlanCsv(const std::string& dir, const opt::JointPlan& plan);

/// Writes the 1 kHz CSV logs of a simulation into `dir`.
void WriteSimulationLogs(const std::string& dir, const opt::SrbPlan& srb,
                         const JumpSimulationResult& result);

/// The summaries of the plans in summary.json: {"status", "success", "timings_s", ...} of the SRB
/// plan, {"status", "success", "solve_time_s", ...} of the joint plan (null if it did not run).
nlohmann::ordered_json SrbSummary(const opt::SrbPlan& plan);
nlohmann::ordered_json FullBodySummary(const opt::JointPlan& plan);
/// The plan's physics figures (opt::CheckPlanPhysics) as summary.json's full_body.physics.
nlohmann::ordered_json PlanPhysicsJson(const opt::PlanPhysics& physics);

/// Writes `dir`/summary.json (the run's summary; `simulation` may be null) and returns it.
nlohmann::ordered_json WriteSummary(const std::string& dir, const opt::JumpTask& task,
                                    const JumpPlans& plans,
                                    const nlohmann::ordered_json& simulation);

}  // namespace caper::cli
