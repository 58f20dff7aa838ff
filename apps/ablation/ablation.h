#pragma once

// The ablations (the paper's §IV-B comparisons and a few more): each one is the
// standard Fig. 2 pipeline (AddJumpPipeline / SimulateJump) with one block swapped through
// JumpPipelineBlocks, everything else the same; the line that swaps is marked "THE SWAP" in
// ablation.cc. Each returns typed rows (what the tests assert on) and can be turned into an
// AblationTable (what `caper ablate` writes as JSON and Markdown).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimization/full_body/joint_plan.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/pipeline/jump_simulation.h"

namespace caper::ablation {

/// A result table: one row per variant, cells already formatted, and the same rows as JSON.
struct AblationTable {
  std::string ablation;  ///< "timing", "landing", ...
  std::string task;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  nlohmann::ordered_json json;  ///< {"ablation", "task", "rows": [{...}, ...], "notes"}
  std::string notes;            ///< one paragraph under the table ("" if none)
};

/// The table as Markdown: a "### ablation: task" heading, the table, the notes.
std::string ToMarkdown(const AblationTable& table);

/// Settings shared by the ablations (pass a named object: GCC 12 warns, falsely, about a
/// defaulted temporary of it).
struct AblationOptions {
  JumpSimulationOptions simulation;  ///< also carries the pipeline's options (planners, gains)
  /// Rear-leg joints (indices into the 12 joints, A1 order FR, FL, RR, RL × hip, thigh, calf).
  std::vector<int> rear_joints = {6, 7, 8, 9, 10, 11};
  double torque_limit_nm = 33.5;      ///< the A1's effort limit
  double saturation_fraction = 0.99;  ///< |τ| ≥ fraction · limit counts as saturated
  double settle_tilt_deg = 2.0;       ///< settle time: tilt within this ...
  double settle_speed_m_s = 0.01;     ///< ... and trunk speed within this, from then on
};

/// Peak |τ| over `joints` of the plan's knot torques (N·m), and the time (s) during which at least
/// one of them has |τ| ≥ fraction · limit, counting each knot interval dt whose start knot does.
struct TorqueSaturation {
  double peak_nm = 0.0;
  double saturated_s = 0.0;
};
TorqueSaturation PlanTorqueSaturation(const opt::JointPlan& plan, const std::vector<int>& joints,
                                      double limit_nm, double fraction);

// ---------------------------------------------------------------------------------------------
// timing: SrbPlanner vs ManualTimingPlanner (paper Figs. 4, 5).

struct TimingVariant {
  std::string label;              ///< "optimal", "manual (550 ms flight)", ...
  std::vector<double> durations;  ///< empty: the optimal timings (the standard SrbPlanner)
};

struct TimingRow {
  std::string label;
  std::vector<double> durations;  ///< the plan's T_i (the manual ones, or the optimal)
  std::string srb_status;         ///< "ok" or the SRB failure
  std::string full_body_status;   ///< "ok", the solver's status, or "not run" (SRB failed)
  bool planned = false;           ///< both optimizations solved
  double full_body_solve_s = 0.0;
  TorqueSaturation rear;  ///< rear-leg torques of the full-body plan (also for a failed solve)
  bool simulated = false;
  JumpOutcome outcome;  ///< the closed loop, when planned
  /// Closed loop, before touchdown: time (1 kHz samples) with some rear-leg joint's applied
  /// torque at |τ| ≥ fraction · limit, and its peak.
  TorqueSaturation rear_applied;
};

/// For each variant: the pipeline's planners with the SRB planner swapped for a
/// ManualTimingPlanner at the variant's durations (none for "optimal"), the full-body problem on
/// its plan (PlanFullBody, so a failed solve is reported with its status rather than thrown), the
/// rear-leg torque saturation of that plan and, if it solved, the closed loop. Does not throw for
/// a failed solve; throws std::invalid_argument for durations that do not fit the task.
std::vector<TimingRow> TimingAblation(const opt::JumpTask& task,
                                      const std::vector<TimingVariant>& variants,
                                      const AblationOptions& options);
AblationTable TimingTable(const opt::JumpTask& task, const std::vector<TimingRow>& rows);

/// The paper's manual choice for a task: its optimal stance durations and a long flight of
/// 550 ms; and a too-short flight (40 % of the optimal flight, at most 0.1 s). `optimal` are the
/// optimal T_i; the flight is the last phase without stance feet.
std::vector<TimingVariant> PaperTimingVariants(const opt::JumpTask& task,
                                               const std::vector<double>& optimal);

// ---------------------------------------------------------------------------------------------
// landing: LandingQpController vs PosturePdController.

struct LandingRow {
  std::string controller;
  JumpOutcome outcome;
  double peak_normal_force_n = 0.0;  ///< max over t ≥ touchdown of Σ f_z (all feet)
  double peak_foot_force_n = 0.0;    ///< max over t ≥ touchdown of one foot's f_z
  double max_tilt_deg = 0.0;         ///< max trunk tilt over t ≥ touchdown
  double settle_time_s = -1.0;       ///< after touchdown; -1: not settled within the logged second
};

/// The closed loop on the given plans with the QP landing controller (the default) and with the
/// PosturePdController (kp, kd) swapped in. Throws what SimulateJump throws.
std::vector<LandingRow> LandingAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                        const opt::JointPlan& joint_plan,
                                        const AblationOptions& options, double kp = 40.0,
                                        double kd = 1.0);
AblationTable LandingTable(const opt::JumpTask& task, const std::vector<LandingRow>& rows);

/// Touchdown metrics of a run's logs (LandingRow without the controller's name).
LandingRow LandingMetrics(const JumpSimulationResult& result, const AblationOptions& options);

// ---------------------------------------------------------------------------------------------
// integrator: each PlantIntegrator on the same plans.

struct IntegratorRow {
  std::string integrator;
  JumpOutcome outcome;
};
/// The closed loop on the same plans with every PlantIntegrator, the default first.
std::vector<IntegratorRow> IntegratorAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                              const opt::JointPlan& joint_plan,
                                              const AblationOptions& options);
AblationTable IntegratorTable(const opt::JumpTask& task, const std::vector<IntegratorRow>& rows);

// ---------------------------------------------------------------------------------------------
// solver: the SRB timing problem with Ipopt and with NLopt SLSQP.

struct SolverRow {
  std::string backend;
  opt::SrbSolveReport report;
  std::vector<double> durations;
};

/// SolveSrbTiming on `task` at `knot_scale` with each back end (the options' `backend` swapped):
/// Ipopt with DefaultSrbSolverOptions, NLopt SLSQP with tolerance 1e-6, constraint tolerance
/// 1e-6 and at most `nlopt_max_evaluations` objective evaluations. SLSQP is dense (O(n³) per
/// step), hence a reduced problem.
std::vector<SolverRow> SolverAblation(const opt::JumpTask& task, double knot_scale,
                                      int nlopt_max_evaluations = 2000);
AblationTable SolverTable(const opt::JumpTask& task, double knot_scale,
                          const std::vector<SolverRow>& rows);

// ---------------------------------------------------------------------------------------------
// plant: the plant swapped for a perturbed one, the plans unchanged.

struct PlantRow {
  std::string plant;
  JumpOutcome outcome;
};

/// The A1 plant with its trunk's spatial inertia (mass, first moment, rotational inertia) scaled
/// so that the robot's total mass is `mass_factor` times the URDF's (a payload in the trunk,
/// its COM unchanged), on the task's terrain. Throws std::invalid_argument if the model has no
/// body named "trunk" or the factor cannot be reached (trunk mass would be ≤ 0).
std::unique_ptr<MultibodyPlant> MakeHeavierA1Plant(const opt::JumpTask& task, double mass_factor,
                                                   MultibodyPlantConfig config = {});

/// Nominal, mass +10 % (MakeHeavierA1Plant), friction 0.4 and 1.0, each the plant block
/// swapped, the plans unchanged.
std::vector<PlantRow> PlantAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                    const opt::JointPlan& joint_plan,
                                    const AblationOptions& options);
AblationTable PlantTable(const opt::JumpTask& task, const std::vector<PlantRow>& rows);

// ---------------------------------------------------------------------------------------------
// model: FullBodyPlanner vs SrbKinematicsPlanner (paper §IV-B, Fig. 3: SRB + full-body
// kinematics, ref. [9], against full-body TO).

struct ModelRow {
  std::string planner;
  bool kinematics_baseline = false;  ///< the SrbKinematicsPlanner's row (else the full-body's)
  std::string status;                ///< "ok", or why the planner gave no plan (its error message)
  bool planned = false;
  double target_yaw_deg = 0.0;      ///< the task's landing heading (world z)
  double plan_final_yaw_deg = 0.0;  ///< the plan's last knot's base heading
  TorqueSaturation torque;          ///< over all joints of the plan (0.99 · limit)
  bool simulated = false;
  JumpOutcome outcome;                     ///< the closed loop (final_yaw_error_deg, ...)
  double touchdown_yaw_deg = 0.0;          ///< closed loop: heading at the detector's touchdown
  double closed_loop_final_yaw_deg = 0.0;  ///< closed loop: heading at the end (touchdown + 1 s)
  /// |touchdown_yaw_deg − target_yaw_deg| (wrapped): the heading the jump itself delivered,
  /// before the landing QP (which servoes the heading with the feet down) corrects it.
  double touchdown_yaw_error_deg = 0.0;
  /// The baseline's push-off: stance knots its legs could not reach (see SrbKinematicsReport).
  int early_lift_off_knots = 0;
  double max_lift_off_deficit_m = 0.0;
};

/// The closed loop of the standard full-body plan `joint_plan_full_body` (made by the
/// FullBodyPlanner on `srb`), and of the SrbKinematicsPlanner's plan on the same SRB plan: the
/// pipeline with the full-body planner swapped for the baseline (its options from the pipeline's
/// FullBodyPlannerOptions, SrbKinematicsPlannerOptions::FromFullBody), its `joint_plan` evaluated,
/// then run like the first (SimulateJump). Headings are world-z yaw in (−180, 180] deg. A
/// baseline that cannot plan (a stance foot out of reach, a joint too fast) is a row with its
/// message, not an exception. Throws what SimulateJump throws, and std::invalid_argument (from
/// the block) when the SRB plan does not fit the task or the model.
std::vector<ModelRow> ModelAblation(const opt::JumpTask& task, const opt::SrbPlan& srb,
                                    const opt::JointPlan& joint_plan_full_body,
                                    const AblationOptions& options);
AblationTable ModelTable(const opt::JumpTask& task, const std::vector<ModelRow>& rows);

}  // namespace caper::ablation
