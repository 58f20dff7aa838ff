#pragma once

// `caper model URDF [--json] [--fixed-base] [--q ..] [--v ..] [--tau ..]`: the dynamics quantities
// of a robot at one state.
//
// Conventions (Pinocchio's): q = [base position (3), base quaternion (x, y, z, w) (4), joint angles
// in joint_names order]; v = [base linear velocity (3), base angular velocity (3), both in the base
// frame, joint velocities]; tau has nv entries (zeros on the base). With --fixed-base there is no
// base block. joint_names is the order of the joint coordinates: depth-first from the root link,
// children in the order their joints appear in the URDF. Defaults: neutral q, v = 0, tau = 0.
// Output (--json): nq, nv, joint_names, total_mass, com, mass_matrix (row-major nested arrays),
// bias (C(q, v) v + g), gravity, aba (qdd for tau), frames (link name -> world position).
// Bad input: one line `caper model: <file or argument>: <what>` on stderr, exit code 2.

#include <CLI/CLI.hpp>

namespace caper::cli {

void AddModelCommand(CLI::App& app);

}  // namespace caper::cli
