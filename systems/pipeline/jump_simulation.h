#pragma once

#include <memory>
#include <string>

#include "framework/primitives/vector_log.h"
#include "framework/simulator/simulator.h"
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
  /// Keep the 1 kHz logs (JumpSimulationResult::logs; the outcome's torque peaks come from
  /// them). A Monte Carlo trial that needs only the outcome runs without.
  bool log = true;
  /// The success criteria of a jump: 1 s after touchdown, the trunk tilt, the COM's distance
  /// from the target and the heading error within these, and no body contact.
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
  std::string failure;  ///< "" on success, else the first criterion that failed
  /// The failed criterion's short name: "no_touchdown", "body_contact", "tilt",
  /// "position_error", "heading_error", "interrupted" (a stop was requested: StopRequested())
  /// ("" on success).
  std::string failure_reason;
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
  /// At the plan's lift-off (its first knot without contact force, t_lo): how far the robot's
  /// centroidal momentum is from the plan's, as COM velocity (m/s) and angular momentum about the
  /// COM (N·m·s), and the plan's own angular momentum there; -1 when the plan has no flight.
  double lift_off_time_s = -1.0;
  double lift_off_com_velocity_error_m_s = -1.0;
  double lift_off_angular_momentum_error_nms = -1.0;
  double lift_off_plan_angular_momentum_nms = -1.0;
};

struct JumpSimulationResult {
  JumpOutcome outcome;
  JumpLogs logs;
};

/// The Fig. 2 closed loop for one jump: the diagram of AddJumpPipeline (with `blocks`) plus the
/// 1 kHz logs, in one context. The planners run inside it, when their plans are first asked for
/// (srb_plan(), joint_plan() or Run()); with options.pipeline.plan_cache they answer from it when
/// they can. Not copyable; one Run per object.
class JumpSimulation {
 public:
  /// Builds the diagram. Throws what AddJumpPipeline throws.
  explicit JumpSimulation(const opt::JumpTask& task, const JumpSimulationOptions& options = {},
                          JumpPipelineBlocks blocks = {});
  ~JumpSimulation();
  JumpSimulation(const JumpSimulation&) = delete;
  JumpSimulation& operator=(const JumpSimulation&) = delete;

  const Diagram& diagram() const;
  const JumpPipeline& pipeline() const;
  Context& context();
  /// The simulator (its integrator's statistics after Run).
  const Simulator& simulator() const;

  /// The planners' plans (planned on the first call). Throws what the planners throw: a failed
  /// solve as std::runtime_error naming the block and the solver's status.
  const opt::SrbPlan& srb_plan();
  const opt::JointPlan& joint_plan();

  /// Runs the loop from the plan's first configuration at rest (displaced by `initial_offset`,
  /// see SetJumpInitialState) until options.settle_time after touchdown, or touchdown_wait after
  /// the plan's end if it never lands, logging every log_period, and judges the landing.
  /// Throws what the planners and blocks throw; std::invalid_argument for an empty plan;
  /// std::logic_error when called twice.
  JumpSimulationResult Run(const Eigen::Isometry3d& initial_offset = Eigen::Isometry3d::Identity());

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The loop on given plans: JumpSimulation with both planners replaced by constant sources of
/// `srb_plan` and `joint_plan` (`caper simulate` on a run folder's plans, a hand-made plan).
/// `blocks` may replace the landing controller, the plant, the actuation or the sensing (its
/// planner entries are ignored). Throws std::invalid_argument for an empty plan, and what the
/// blocks throw.
JumpSimulationResult SimulateJump(const opt::JumpTask& task, const opt::SrbPlan& srb_plan,
                                  const opt::JointPlan& joint_plan,
                                  const JumpSimulationOptions& options = {},
                                  JumpPipelineBlocks blocks = {});

}  // namespace caper
