#include "apps/robust/robust_trial.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "framework/primitives/constant_value_source.h"
#include "framework/primitives/discrete_delay.h"
#include "models/a1/a1_model.h"
#include "models/multibody/point_mass.h"
#include "optimization/jump_task/task_terrain.h"
#include "systems/plant/multibody_plant.h"
#include "systems/sensing/state_estimate_noise.h"

namespace caper::robust {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// SplitMix64: a well-mixed 64-bit seed for each (seed, trial) pair.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Uniform on [lo, hi] from 53 random bits: the same numbers with any standard library.
double Uniform(std::mt19937_64& g, double lo, double hi) {
  const double u = static_cast<double>(g() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

}  // namespace

std::vector<std::string> TrialDrawColumns(int num_joints) {
  std::vector<std::string> names{"takeoff_friction", "landing_friction", "payload_mass_kg",
                                 "payload_offset_x_m", "payload_offset_y_m"};
  for (int j = 0; j < num_joints; ++j) names.push_back("torque_scale_" + std::to_string(j));
  for (const char* n : {"latency_s", "landing_height_m", "initial_offset_x_m", "initial_offset_y_m",
                        "initial_heading_deg"}) {
    names.push_back(n);
  }
  return names;
}

std::vector<double> TrialDrawValues(const TrialDraw& d) {
  std::vector<double> v{d.takeoff_friction, d.landing_friction, d.payload_mass_kg,
                        d.payload_offset_m.x(), d.payload_offset_m.y()};
  for (Eigen::Index j = 0; j < d.torque_scale.size(); ++j) v.push_back(d.torque_scale[j]);
  for (const double x : {d.latency_s, d.landing_height_m, d.initial_offset_m.x(),
                         d.initial_offset_m.y(), d.initial_heading_deg}) {
    v.push_back(x);
  }
  return v;
}

TrialDraw DrawTrial(const PerturbationRanges& r, std::uint64_t seed, int index, int num_joints,
                    double nominal_friction, double robot_mass, double joint_pd_period) {
  std::mt19937_64 g(Mix(Mix(seed) ^ static_cast<std::uint64_t>(index)));
  TrialDraw d;
  d.index = index;
  // Every draw happens whether or not its perturbation is on, always in this order.
  const double takeoff = Uniform(g, r.takeoff_friction.lo, r.takeoff_friction.hi);
  const double landing = Uniform(g, r.landing_friction.lo, r.landing_friction.hi);
  const double payload =
      Uniform(g, r.payload_mass_fraction.lo, r.payload_mass_fraction.hi) * robot_mass;
  const double offset_x = Uniform(g, -r.payload_offset_m, r.payload_offset_m);
  const double offset_y = Uniform(g, -r.payload_offset_m, r.payload_offset_m);
  Eigen::VectorXd scale(num_joints);
  for (int j = 0; j < num_joints; ++j) scale[j] = Uniform(g, r.torque_scale.lo, r.torque_scale.hi);
  const int latency_lo = static_cast<int>(std::ceil(r.latency_s.lo / joint_pd_period - 1e-9));
  const int latency_hi = static_cast<int>(std::floor(r.latency_s.hi / joint_pd_period + 1e-9));
  const int latency = std::max(
      latency_lo, static_cast<int>(std::floor(Uniform(g, latency_lo, latency_hi + 1.0 - 1e-12))));
  const double height = Uniform(g, r.landing_height_m.lo, r.landing_height_m.hi);
  // The initial offset: uniform in the disc of radius initial_position_m.
  const double radius = r.initial_position_m * std::sqrt(Uniform(g, 0.0, 1.0));
  const double angle = Uniform(g, 0.0, 2.0 * std::numbers::pi);
  const double heading = Uniform(g, -r.initial_heading_deg, r.initial_heading_deg);
  const std::uint64_t noise_seed = g();

  d.takeoff_friction = r.friction ? takeoff : nominal_friction;
  d.landing_friction = r.friction ? landing : nominal_friction;
  if (r.payload) {
    d.payload_mass_kg = payload;
    d.payload_offset_m = Eigen::Vector2d(offset_x, offset_y);
  }
  d.torque_scale = r.motor_strength ? scale : Eigen::VectorXd::Ones(num_joints);
  d.latency_steps = r.latency ? latency : 0;
  d.latency_s = d.latency_steps * joint_pd_period;
  d.landing_height_m = r.landing_height ? height : 0.0;
  if (r.initial_pose) {
    d.initial_offset_m = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    d.initial_heading_deg = heading;
  }
  d.noise_seed = noise_seed;
  d.sensing = r.sensing;
  return d;
}

double LandingWorldTime(const opt::SrbPlan& plan) {
  for (int i = static_cast<int>(plan.durations.size()) - 1; i >= 0; --i) {
    if (plan.stance_feet[i].empty()) {
      return plan.phase_start_times[i] + 0.5 * plan.durations[i];
    }
  }
  return plan.total_time();
}

JumpSimulationResult RunTrial(const opt::JumpTask& task, const JumpSimulationOptions& base,
                              const PerturbationRanges& ranges, const TrialDraw& d,
                              double landing_after_s, const opt::SrbPlan* srb_plan,
                              const opt::JointPlan* joint_plan) {
  JumpSimulationOptions options = base;
  const JumpPipelineOptions& pipeline = options.pipeline;
  const multibody::Model& nominal = pipeline.model ? *pipeline.model : a1::A1Model();

  // The plant: the nominal robot with the payload on its root body, weaker or stronger motors,
  // the takeoff friction, and the landing world for the landing friction and height.
  multibody::Model model = nominal;
  if (d.payload_mass_kg > 0.0) {
    const int root = 1;
    const Eigen::Vector3d com = model.inertia[root].com();
    multibody::AddPointMass(
        &model, root, d.payload_mass_kg,
        com + Eigen::Vector3d(d.payload_offset_m.x(), d.payload_offset_m.y(), 0.0));
  }
  MultibodyPlantConfig plant = pipeline.plant;
  plant.contact.friction_coefficient = d.takeoff_friction;
  plant.torque_scale = d.torque_scale;
  plant.landing_world.enabled = true;
  plant.landing_world.after_s = landing_after_s;
  plant.landing_world.friction_coefficient = d.landing_friction;
  plant.landing_world.height_offset_m = d.landing_height_m;

  JumpPipelineBlocks blocks;
  if (srb_plan != nullptr && joint_plan != nullptr) {
    blocks.srb_planner = std::make_unique<ConstantValueSource<opt::SrbPlan>>(*srb_plan, "srb_plan");
    blocks.full_body_planner =
        std::make_unique<ConstantValueSource<opt::JointPlan>>(*joint_plan, "joint_plan");
  }
  blocks.plant = std::make_unique<MultibodyPlant>(std::move(model), opt::TaskTerrain(task), plant);
  const int num_joints = static_cast<int>(nominal.nv) - 6;
  if (d.latency_steps > 0) {
    blocks.actuation =
        std::make_unique<DiscreteDelay>(num_joints, pipeline.joint_pd_period, d.latency_steps);
  }
  if (d.sensing) {
    StateNoiseSigmas sigmas;
    sigmas.joint_position = ranges.joint_position_sigma;
    sigmas.joint_velocity = ranges.joint_velocity_sigma;
    sigmas.base_position = ranges.base_position_sigma;
    sigmas.base_rotation = ranges.base_rotation_sigma_deg * kDeg;
    sigmas.base_linear_velocity = ranges.base_linear_velocity_sigma;
    sigmas.base_angular_velocity = ranges.base_angular_velocity_sigma;
    blocks.sensing = std::make_unique<StateEstimateNoise>(
        JointStateLayout::FloatingBase(num_joints), sigmas, ranges.sensing_period_s, d.noise_seed);
  }
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() << d.initial_offset_m.x(), d.initial_offset_m.y(), 0.0;
  offset.linear() =
      Eigen::AngleAxisd(d.initial_heading_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  JumpSimulation jump(task, options, std::move(blocks));
  return jump.Run(offset);
}

}  // namespace caper::robust
