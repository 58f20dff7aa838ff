#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/port_switch.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_timing_options.h"
#include "systems/controllers/cartesian_pd_controller.h"
#include "systems/controllers/contact_detector.h"
#include "systems/controllers/joint_pd_controller.h"
#include "systems/controllers/landing_qp_controller.h"
#include "systems/controllers/predicted_landing_posture.h"
#include "systems/controllers/trajectory_interpolator.h"
#include "systems/planners/full_body_planner.h"
#include "systems/planners/plan_cache.h"
#include "systems/plant/multibody_plant.h"

namespace caper {

/// Gains, rates and settings of the Fig. 2 pipeline, every one used as given (AddJumpPipeline
/// overrides none). The defaults are the A1's.
struct JumpPipelineOptions {
  opt::SrbTimingOptions srb;
  FullBodyPlannerOptions full_body;
  /// Where the planners keep their plans (null: no cache, every diagram plans afresh).
  std::shared_ptr<PlanCache> plan_cache;
  /// The robot as the planners and controllers know it (null: the A1, a1::A1Model()). The plant
  /// may differ (a payload, weaker motors): that is what a robustness trial is.
  std::shared_ptr<const multibody::Model> model;
  /// Rates (s): the reference interpolation and the Cartesian PD (§III: 1 kHz), the joint PD of
  /// eq. (6) (10 kHz), the contact detector and the landing controller.
  double interpolator_period = 1e-3;
  double cartesian_pd_period = 1e-3;
  double joint_pd_period = 1e-4;
  double detector_period = 1e-3;
  double landing_period = 1e-3;
  /// Cartesian PD of the jumping controller (§III), per base-frame axis, every leg.
  Eigen::Vector3d cartesian_kp{400.0, 400.0, 400.0};  // N/m
  Eigen::Vector3d cartesian_kd{8.0, 8.0, 8.0};        // N·s/m
  /// Joint PD of eq. (6), every joint. Stiff, because in a two-leg push the trunk's rotation
  /// about the line through the stance feet follows the joints only as closely as they track:
  /// softer gains let the barrel roll lag at lift-off and come down on its side (benchmarks/
  /// RESULTS.md, "The pipeline in closed loop").
  double joint_kp = 300.0;         // N·m/rad
  double joint_kd = 3.0;           // N·m·s/rad
  double contact_threshold = 8.0;  // N: the detector's normal-force threshold
  /// The landing QP. Its setpoint's (x, y, yaw) are the task's target (TaskLandingSetpoint), its
  /// height `landing.setpoint.height` above the terrain there. It holds the touchdown position
  /// (a landing controller stops the robot; the target check judges where the jump put it), with
  /// horizontal position gains softer than the drop test's (60, 14), which pulled a jump that
  /// fell short towards its target and tipped it over. Its horizontal braking leans on the
  /// vertical support (horizontal_with_vertical) inside a cone of μ = 0.4, the least friction the
  /// robot is meant to land on, not the plan's: the impact's large normal forces stop the
  /// sideways momentum, and the settled stance is not asked for more than the feet can hold
  /// (benchmarks/RESULTS.md, "Robustness"). Its normal forces go up to 600 N a foot, not the
  /// plan's 250: the first feet down take a flip's impact alone, and the joints' torque limits,
  /// not the QP, are what should bound them (the barrel roll and the side flip land 9 points more
  /// often so).
  LandingQpParameters landing = [] {
    LandingQpParameters p;
    p.max_normal_force = 600.0;
    p.kp_position.head<2>().setConstant(10.0);
    p.kd_position.head<2>().setConstant(10.0);
    p.hold_touchdown_position = true;
    p.horizontal_with_vertical = true;
    p.friction_coefficient = 0.4;
    return p;
  }();
  /// Move the landing posture to the touchdown predicted from the sensed flight
  /// (PredictedLandingPosture between the interpolator and the controllers).
  bool predict_landing_posture = false;
  PredictedLandingPostureParameters landing_posture;
  MultibodyPlantConfig plant;
};

/// Blocks that stand in for the defaults (null: the default). Each must offer the default's ports
/// by name: this is how an ablation swaps one block and keeps everything else.
struct JumpPipelineBlocks {
  std::unique_ptr<System> srb_planner;         ///< output `srb_plan` (default SrbPlanner)
  std::unique_ptr<System> full_body_planner;   ///< output `joint_plan`; input `srb_plan` if any
  std::unique_ptr<System> landing_controller;  ///< inputs `state`, `contact`, `q_des`; output `tau`
  std::unique_ptr<MultibodyPlant> plant;       ///< the A1 on the task's terrain by default
  /// Inserted between the controller switch's `tau` and the plant's (same size in and out,
  /// ports `u` and `y`): an actuation delay, a motor model. Null: wired straight.
  std::unique_ptr<System> actuation;
  /// Inserted between the plant's `state` and every controller's (ports `u` and `y`): what the
  /// controllers sense, e.g. with noise. Null: the controllers read the plant's state.
  std::unique_ptr<System> sensing;
};

/// The blocks of one pipeline inside the builder's diagram (owned by the diagram).
struct JumpPipeline {
  System* srb_planner = nullptr;
  System* full_body_planner = nullptr;
  TrajectoryInterpolator* interpolator = nullptr;
  PredictedLandingPosture* landing_posture = nullptr;  ///< null unless predict_landing_posture
  CartesianPdController* cartesian_pd = nullptr;
  JointPdController* joint_pd = nullptr;
  ContactDetector* detector = nullptr;
  System* landing_controller = nullptr;
  PortSwitch* controller_switch = nullptr;
  System* actuation = nullptr;  ///< null when not inserted
  System* sensing = nullptr;    ///< null when not inserted
  MultibodyPlant* plant = nullptr;
  /// The state the controllers read: the sensing block's `y`, else the plant's `state`.
  const OutputPort* sensed_state = nullptr;
};

/// The paper's Fig. 2 for `task`, added to `builder`:
///
///   srb_planner ─srb_plan→ full_body_planner ─joint_plan→ interpolator (1 kHz)
///   interpolator ─foot_pos_des, foot_vel_des, tau_des→ cartesian_pd (1 kHz) ─tau_ff→
///   joint_pd (10 kHz, eq. 6, also q_des, v_des) ─tau→ controller_switch[jumping]
///   landing_controller (1 kHz QP; contact, q_des) ─tau→ controller_switch[landing]
///   plant ─contact_forces→ detector (posing_time from the interpolator) ─mode→ controller_switch
///   controller_switch ─tau→ [actuation] → plant ─state→ [sensing] → cartesian_pd, joint_pd,
///   landing_controller
/// (the rates are the options'; the bracketed blocks only when given). The planners and the
/// controllers know the robot as options.model; the plant is blocks.plant, or the A1 on the
/// task's terrain with options.plant. Set the plant's initial state with SetJumpInitialState once
/// the diagram is built.
/// Throws what the blocks throw, and std::invalid_argument (from the builder) naming the block and
/// port when a replacement block lacks a port the pipeline wires.
JumpPipeline AddJumpPipeline(DiagramBuilder* builder, const opt::JumpTask& task,
                             JumpPipelineBlocks blocks = {},
                             const JumpPipelineOptions& options = {});

/// The landing setpoint of a task (see AddJumpPipeline), for a controller standing at
/// `standing_height` above the terrain.
LandingSetpoint TaskLandingSetpoint(const opt::JumpTask& task, double standing_height);

/// Puts the plant of `pipeline` at the plan's first configuration, at rest, displaced by
/// `offset` (the whole robot: base position + offset.translation(), base rotation
/// offset.linear() · R, joints unchanged). Evaluates the `joint_plan` output (running the
/// planners if they have not run). `root` is the diagram's context.
void SetJumpInitialState(const Diagram& diagram, const JumpPipeline& pipeline, Context* root,
                         const Eigen::Isometry3d& offset = Eigen::Isometry3d::Identity());

}  // namespace caper
