#pragma once

// The stages `caper run`, `caper optimize` and `caper simulate` share: planning with a cache in
// the output folder, the closed-loop simulation, and the run folder's files (see DESIGN.md, "The
// run folder": summary.json, task.yaml, srb_plan.json, joint_plan.json, and the 1 kHz CSV logs
// state, reference, torque, contact_forces and mode).

#include <functional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "optimization/full_body/joint_plan.h"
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
  bool use_cache = true;    ///< reuse the folder's plans when the task, model and options match
  bool progress = false;    ///< solver progress on one updating stderr line
  double full_body_max_wall_time_s = 600.0;
  JumpSimulationOptions simulation;
};

/// Both optimizations' results, fresh or from the cache.
struct JumpPlans {
  opt::SrbPlan srb;
  opt::JointPlan joint_plan;
  nlohmann::ordered_json srb_summary;        ///< {"status", "success", "timings_s", ...}
  nlohmann::ordered_json full_body_summary;  ///< {"status", "success", ...}; empty if not run
  bool ok() const;
  bool from_cache = false;
};

/// The task named on the command line (built-in name or YAML path), as BadInput on failure.
opt::JumpTask LoadTaskOrThrow(const std::string& name_or_path);

/// Creates the folder (and parents). Throws BadInput naming it if that fails.
void MakeRunDirectory(const std::string& dir);

/// Plans the jump: the SRB timing optimization, then (if it solved) the full-body one, writing
/// task.yaml, srb_plan.json, joint_plan.json and plans.json (their summaries and the cache key)
/// into options.out_dir. With use_cache and a plans.json whose key matches (the task file's
/// contents, the model's URDF, dt, knot scale), nothing is solved and the saved plans are read.
JumpPlans PlanJump(const opt::JumpTask& task, const JumpRunOptions& options);

/// Reads the plans and the task of a run folder (for `caper simulate`). Throws BadInput naming the
/// file and key when something is missing or malformed.
JumpPlans LoadJumpPlans(const std::string& dir, opt::JumpTask* task);

/// Writes `dir`/joint_plan.csv: time, the configuration (x, y, z, qx, qy, qz, qw, joints) and the
/// `<joint>_tau` torques per knot (what the report draws when there is no simulation).
void WriteJointPlanCsv(const std::string& dir, const opt::JointPlan& plan);

/// Writes the 1 kHz CSV logs of a simulation into `dir`.
void WriteSimulationLogs(const std::string& dir, const opt::SrbPlan& srb,
                         const JumpSimulationResult& result);

/// Writes `dir`/summary.json (the run's summary; `simulation` may be null) and returns it.
nlohmann::ordered_json WriteSummary(const std::string& dir, const opt::JumpTask& task,
                                    const JumpPlans& plans,
                                    const nlohmann::ordered_json& simulation);

}  // namespace caper::cli
