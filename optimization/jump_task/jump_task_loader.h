#pragma once

#include <string>
#include <vector>

#include "optimization/jump_task/jump_task.h"

namespace caper::opt {

// Jump tasks in YAML. The schema mirrors JumpTask (snake_case keys; see data/tasks/*.yaml):
//
//   name: lateral_jump                  # required
//   description: "..."                  # optional, ""
//   robot: a1                           # optional, "a1"
//   feet: [FR, FL, RR, RL]              # optional, that list
//   start:  {position: [x, y, z], rotation_vector: [rx, ry, rz]}    # position required
//   target: {position: [x, y, z], rotation_vector_deg: [0, 0, 90]}  # position required
//   platforms: [{name: box, center: [x, y, z], size: [sx, sy, sz]}] # optional, none
//   schedule:                           # required, one entry per contact phase
//     - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
//     - {name: flight, feet: [], knots: 14, duration: [0.15, 0.5]}  # initial: the midpoint
//   total_time: [min, max]              # required (s)
//   friction: 0.6                       # optional; the rest default to JumpTask's values
//   normal_force: [min, max]
//   clearance: {body: 0.1, foot: 0.0}
//   foot_workspaces: [{foot: FR, center: [x, y, z], radius: r}]   # every foot or none
//   weights: {angular_velocity: 0.01, force: 1e-4, rotation: 10, touchdown_velocity: 0}
//   taylor_exponential: false
//   full_body: {pre_landing_knots: 0, final_joint_angles: [...], min_normal_force: 5,
//               joint_friction: true, weights: {configuration: 1, torque: 1e-3, terminal: 10},
//               dt: 0.01, phase_dt: {rear_legs: 0.005}, momentum_transcription: true,
//               rolling_contact: true,   # false: forces at the foot centres, held in place
//               effort_fraction: 1, speed_fraction: 1}  # plan within these fractions of limits
//
// Rotation vectors are in rad under `rotation_vector`, or in degrees under `rotation_vector_deg`
// (one of the two, both optional, zero by default). Every mapping is closed: an unknown key is an
// error, as are a wrong type, a missing required key, a vector of the wrong length, a non-finite
// number and whatever ValidateJumpTask rejects. Errors are std::invalid_argument with one line
// `<source>:<line>: <key path>: <what>`, e.g. `x.yaml:12: schedule[1].knots: must be >= 1, got 0`.

/// Parses a task from YAML text; `source_name` names it in errors and becomes JumpTask::source.
JumpTask ParseJumpTask(const std::string& yaml_text, const std::string& source_name);

/// Reads and parses the YAML file at `path`.
JumpTask LoadJumpTask(const std::string& path);

/// The names of the tasks shipped in data/tasks (file stems, sorted), as installed in the data
/// folder (framework/common/find_resource.h). Throws caper::ResourceNotFound if it is missing.
std::vector<std::string> BuiltinTaskNames();

/// The path of built-in task `name`; throws std::invalid_argument listing the names if unknown.
std::string BuiltinTaskPath(const std::string& name);

/// A built-in task by name, or a task file by path.
JumpTask LoadTask(const std::string& name_or_path);

}  // namespace caper::opt
