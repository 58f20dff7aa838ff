#pragma once

#include <string>

#include "framework/primitives/vector_log.h"
#include "optimization/full_body/joint_plan.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/pipeline/jump_pipeline.h"
#include "systems/plant/plant_integrator.h"

namespace caper {

/// Settings of a closed-loop jump simulation.
struct JumpSimulationOptions {
  JumpPipelineOptions pipeline;
  PlantIntegrator integrator = kDefaultPlantIntegrator;
  double settle_time = 1.0;     ///< s after touchdown at which the landing is judged
  double touchdown_wait = 1.5;  ///< s after the plan's end without touchdown: a failure
  double log_period = 1e-3;     ///< s
  /// The success criteria of a jump (issue #6): 1 s after touchdown, the trunk tilt, the COM's
  /// distance from the target and the heading error within these, and no body contact.
  double max_tilt_deg = 10.0;
  double max_position_error_m = 0.1;
  double max_yaw_error_deg = 10.0;
};

/// The 1 kHz logs of a run, each sample taken at the same instants.
struct JumpLogs {
  VectorLog state;                  ///< plant [q; v] (nq + nv)
  VectorLog q_des, v_des, tau_des;  ///< interpolator outputs (joints)
  VectorLog tau;                    ///< the torque sent to the plant (after the switch)
  VectorLog contact_forces;         ///< plant, 3 per foot, world
  VectorLog mode;                   ///< detector mode (0 jumping, 1 landing)
  VectorLog contact;                ///< detector contact flags, one per foot
};

/// The closed-loop outcome, as `caper run` reports it.
struct JumpOutcome {
  bool success = false;
  std::string failure;                  ///< "" on success, else the first criterion that failed
  double touchdown_time_s = -1.0;       ///< when the detector switched to landing (-1: never)
  double final_position_error_m = 0.0;  ///< |COM − target| at touchdown + settle_time
  double final_yaw_error_deg = 0.0;
  double final_tilt_deg = 0.0;
  double max_tilt_after_landing_deg = 0.0;  ///< over [touchdown, touchdown + settle_time]
  bool body_contact = false;  ///< a knee or trunk corner touched the terrain at some step
  double simulated_time_s = 0.0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;          ///< simulated / wall time
  double max_torque_nm = 0.0;            ///< of the torque the plant applies (saturated)
  double max_commanded_torque_nm = 0.0;  ///< of the controllers' command, before saturation
};

struct JumpSimulationResult {
  JumpOutcome outcome;
  JumpLogs logs;
};

/// Runs the Fig. 2 closed loop on given plans: the pipeline of AddJumpPipeline with both planners
/// replaced by constant sources of `srb_plan` and `joint_plan` (so a cached or hand-made plan runs
/// exactly like a fresh one), from the plan's first configuration at rest, until `settle_time`
/// after touchdown (or `touchdown_wait` after the plan's end if it never lands), logging every
/// `log_period`. `blocks` may replace the landing controller or the plant (its planner entries are
/// ignored). Throws std::invalid_argument for an empty plan, and what the blocks throw.
JumpSimulationResult SimulateJump(const opt::JumpTask& task, const opt::SrbPlan& srb_plan,
                                  const opt::JointPlan& joint_plan,
                                  const JumpSimulationOptions& options = {},
                                  JumpPipelineBlocks blocks = {});

}  // namespace caper
