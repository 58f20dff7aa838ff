#pragma once

#include <Eigen/Core>

#include "models/srb/srb_model.h"

namespace caper::a1 {

// Single-rigid-body stand-ins for the A1 of models/a1/a1.urdf (4.713 kg trunk, 12.453 kg total).
//
// The SRB inertia of choice is the composite inertia of the whole robot about its COM at a nominal
// pose. The multibody model computes that from the URDF (CRBA / centroidal inertia); until it is
// used for that, the constants below are the values tabulated for this mass distribution (the
// unitree_mujoco A1 with legs hanging symmetric, hip = 0; its hip offsets differ from ours by a
// few millimetres, which moves these numbers by about 1 %). The trunk-only inertia, about 10x
// smaller, is what many A1 MPC codes and the paper's Table I use.
enum class A1SrbInertia {
  kCompositeCrouch,    // legs at (0, 1.2566, -2.355), the pre-jump crouch
  kCompositeStanding,  // legs at (0, 0.9, -1.8)
  kTrunkOnly,          // the 4.713 kg trunk alone (Table I: 0.017, 0.056, 0.065)
};

// Diagonal of the composite inertia about the whole-robot COM, trunk axes, kg·m².
inline const Eigen::Vector3d kA1CompositeInertiaCrouch{0.1124, 0.3684, 0.4309};
inline const Eigen::Vector3d kA1CompositeInertiaStanding{0.1423, 0.3880, 0.4206};
// Full trunk inertia about the trunk COM, trunk axes, kg·m² (the URDF's trunk link).
Eigen::Matrix3d A1TrunkInertia();
// The rounded whole-robot mass of the paper's Table I, kg (the URDF's sum is
// A1Parameters::total_mass, 12.453 kg).
inline constexpr double kA1PaperMass = 12.0;

// The SRB model with the whole-robot mass (A1Parameters::total_mass) and the chosen inertia,
// gravity (0, 0, -9.81).
srb::SrbModel<double> MakeA1SrbModel(A1SrbInertia inertia = A1SrbInertia::kCompositeCrouch);

}  // namespace caper::a1
