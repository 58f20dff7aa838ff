#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/robust/perturbations.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/pipeline/jump_simulation.h"

namespace caper::robust {

/// One trial's world, drawn from the ranges (the nominal value where a perturbation is off).
struct TrialDraw {
  int index = 0;
  double takeoff_friction = 0.6;
  double landing_friction = 0.6;
  double payload_mass_kg = 0.0;
  Eigen::Vector2d payload_offset_m = Eigen::Vector2d::Zero();
  Eigen::VectorXd torque_scale;  ///< one factor per joint
  int latency_steps = 0;         ///< joint PD periods
  double latency_s = 0.0;
  double landing_height_m = 0.0;
  Eigen::Vector2d initial_offset_m = Eigen::Vector2d::Zero();
  double initial_heading_deg = 0.0;
  std::uint64_t noise_seed = 0;
  bool sensing = false;
};

/// The values a trial draws, as named columns (trials.csv, the report's scatter plots).
std::vector<std::string> TrialDrawColumns(int num_joints);
std::vector<double> TrialDrawValues(const TrialDraw& draw);

/// Trial `index`'s draw: every value is drawn, in a fixed order, from a generator seeded by
/// (seed, index) alone, whatever is switched off (then the nominal value is kept): so a trial is
/// the same world whichever other trials run, on however many threads, and switching one
/// perturbation off leaves the others' draws as they were. `nominal_friction` is the task's
/// plant friction; `robot_mass` scales the payload; `joint_pd_period` quantizes the latency.
TrialDraw DrawTrial(const PerturbationRanges& ranges, std::uint64_t seed, int index, int num_joints,
                    double nominal_friction, double robot_mass, double joint_pd_period);

/// The closed loop of one trial: the Fig. 2 pipeline of `options` (its planners answer from
/// options.pipeline.plan_cache) with the plant, actuation and sensing blocks of the draw (the
/// sensing noise's sigmas from `ranges`), from the plan's start displaced by the draw's initial
/// offset. `landing_after_s` is when the landing world may switch in (mid-flight of the plan).
/// Throws what the blocks throw.
/// With `srb_plan` and `joint_plan` the planners are replaced by constant sources of them.
JumpSimulationResult RunTrial(const opt::JumpTask& task, const JumpSimulationOptions& options,
                              const PerturbationRanges& ranges, const TrialDraw& draw,
                              double landing_after_s, const opt::SrbPlan* srb_plan = nullptr,
                              const opt::JointPlan* joint_plan = nullptr);

/// Mid-flight of the plan's last flight phase (the phase without stance feet), or its end.
double LandingWorldTime(const opt::SrbPlan& plan);

}  // namespace caper::robust
