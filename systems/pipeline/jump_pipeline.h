#pragma once

#include <memory>

#include <Eigen/Core>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/port_switch.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_timing_options.h"
#include "systems/controllers/cartesian_pd_controller.h"
#include "systems/controllers/contact_detector.h"
#include "systems/controllers/joint_pd_controller.h"
#include "systems/controllers/landing_qp_controller.h"
#include "systems/controllers/trajectory_interpolator.h"
#include "systems/planners/full_body_planner.h"
#include "systems/plant/multibody_plant.h"

namespace caper {

/// Gains and settings of the Fig. 2 pipeline. The defaults are the A1's.
struct JumpPipelineOptions {
  opt::SrbTimingOptions srb;
  FullBodyPlannerOptions full_body;
  /// Cartesian PD of the jumping controller (§III), per base-frame axis, every leg; 1 kHz.
  Eigen::Vector3d cartesian_kp{400.0, 400.0, 400.0};  // N/m
  Eigen::Vector3d cartesian_kd{8.0, 8.0, 8.0};        // N·s/m
  /// Joint PD of eq. (6), every joint; 10 kHz. Stiff, because in a two-leg push the trunk's
  /// rotation about the line through the stance feet follows the joints only as closely as they
  /// track: with (20, 0.8) the barrel roll lagged 13° at lift-off, the tilted leg forces pushed the
  /// body the wrong way and it came down on its side; with (300, 3) it lands (measured, RESULTS;
  /// (200, 2) touched a knee down on landing, (400, 4) landed 0.12 m off).
  double joint_kp = 300.0;         // N·m/rad
  double joint_kd = 3.0;           // N·m·s/rad
  double contact_threshold = 8.0;  // N: the detector's normal-force threshold
  /// The landing QP. Its setpoint is the task's target and it holds the touchdown position; its
  /// horizontal position gains are softer than the drop test's (60, 14): with those the lateral
  /// jump stopped 0.17 m from the target and the forward jump fell; with (10, 10) the forward hop,
  /// the lateral jump and the forward jump stop 0.02, 0.04 and 0.05 m from it (measured).
  LandingQpParameters landing = [] {
    LandingQpParameters p;
    p.kp_position.head<2>().setConstant(10.0);
    p.kd_position.head<2>().setConstant(10.0);
    return p;
  }();
  MultibodyPlantConfig plant;
};

/// Blocks that stand in for the defaults (null: the default). Each must offer the default's ports
/// by name: this is how an ablation swaps one block and keeps everything else.
struct JumpPipelineBlocks {
  std::unique_ptr<System> srb_planner;         ///< output `srb_plan` (default SrbPlanner)
  std::unique_ptr<System> full_body_planner;   ///< output `joint_plan`; input `srb_plan` if any
  std::unique_ptr<System> landing_controller;  ///< inputs `state`, `contact`, `q_des`; output `tau`
  std::unique_ptr<MultibodyPlant> plant;       ///< the A1 on the task's terrain by default
};

/// The blocks of one pipeline inside the builder's diagram (owned by the diagram).
struct JumpPipeline {
  System* srb_planner = nullptr;
  System* full_body_planner = nullptr;
  TrajectoryInterpolator* interpolator = nullptr;
  CartesianPdController* cartesian_pd = nullptr;
  JointPdController* joint_pd = nullptr;
  ContactDetector* detector = nullptr;
  System* landing_controller = nullptr;
  PortSwitch* controller_switch = nullptr;
  MultibodyPlant* plant = nullptr;
};

/// The paper's Fig. 2 for `task`, added to `builder`:
///
///   srb_planner ─srb_plan→ full_body_planner ─joint_plan→ interpolator (1 kHz)
///   interpolator ─foot_pos_des, foot_vel_des, tau_des→ cartesian_pd (1 kHz) ─tau_ff→
///   joint_pd (10 kHz, eq. 6, also q_des, v_des) ─tau→ controller_switch[jumping]
///   landing_controller (1 kHz QP; contact, q_des) ─tau→ controller_switch[landing]
///   plant ─contact_forces→ detector (posing_time from the interpolator) ─mode→ controller_switch
///   controller_switch ─tau→ plant ─state→ cartesian_pd, joint_pd, landing_controller
///
/// The landing setpoint is the task's target: its (x, y), the yaw of R_start·Exp(φ) and the
/// standing height above the terrain there. Set the plant's initial state with
/// SetJumpInitialState once the diagram is built.
/// Throws what the blocks throw, and std::invalid_argument (from the builder) naming the block and
/// port when a replacement block lacks a port the pipeline wires.
JumpPipeline AddJumpPipeline(DiagramBuilder* builder, const opt::JumpTask& task,
                             JumpPipelineBlocks blocks = {},
                             const JumpPipelineOptions& options = {});

/// The landing setpoint of a task (see AddJumpPipeline), for a controller standing at
/// `standing_height` above the terrain.
LandingSetpoint TaskLandingSetpoint(const opt::JumpTask& task, double standing_height);

/// Puts the plant of `pipeline` at the plan's first configuration, at rest. Evaluates the
/// `joint_plan` output (running the planners if they have not run). `root` is the diagram's
/// context.
void SetJumpInitialState(const Diagram& diagram, const JumpPipeline& pipeline, Context* root);

}  // namespace caper
