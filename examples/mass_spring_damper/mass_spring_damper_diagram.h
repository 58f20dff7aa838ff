#pragma once

#include <memory>

#include "framework/core/diagram.h"

namespace caper::examples {

/// The numbers of the demo: a 1 kg mass on a 100 N/m spring with 0.5 N·s/m damping, starting at
/// rest at x = 0, driven to x = 0.1 m by a 1 kHz outer PD whose output is the feedforward of a
/// 10 kHz inner PD (the structure of the paper's Fig. 2: Cartesian PD at 1 kHz, joint PD at 10
/// kHz).
struct MassSpringDamperSetup {
  double mass = 1.0, stiffness = 100.0, damping = 0.5;
  double setpoint = 0.1;
  double outer_period = 1e-3, outer_kp = 40.0, outer_kd = 2.0;
  double inner_period = 1e-4, inner_kp = 60.0, inner_kd = 4.0;
  double log_period = 1e-3;
  int log_reserve = 4000;  // samples preallocated, so logging does not allocate
};

/// Subsystem names in the built diagram: "plant", "outer_pd", "inner_pd", "zero_feedforward",
/// "log" (a VectorLogSink of the plant's state, periodic at setup.log_period).
std::unique_ptr<Diagram> BuildMassSpringDamperDiagram(const MassSpringDamperSetup& setup);

}  // namespace caper::examples
