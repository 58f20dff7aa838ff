#pragma once

#include <Eigen/Core>

#include "models/srb/srb_model.h"

namespace caper::a1 {

// Single-rigid-body stand-ins for the A1 of models/a1/a1.urdf (4.713 kg trunk, 12.453 kg total).
//
// The SRB inertia of choice is the composite inertia of the whole robot about its COM at a nominal
// pose. The constants below are that inertia for a1.urdf with every leg at the pose (hip = 0),
// computed from the URDF's links (test/models/a1/a1_srb_model_test.cc recomputes them); they are
// 1-2 % below the values tabulated for the unitree_mujoco A1, whose hips sit a few mm further out.
// The multibody model (CRBA / centroidal inertia) computes the same for any pose. The trunk-only
// inertia, 6-7x smaller, is what many A1 MPC codes and the paper's Table I use.
enum class A1SrbInertia {
  kCompositeCrouch,    // legs at (0, 1.2566, -2.355), the pre-jump crouch
  kCompositeStanding,  // legs at (0, 0.9, -1.8)
  kTrunkOnly,          // the 4.713 kg trunk alone (Table I: 0.017, 0.056, 0.065)
};

// Composite inertia about the whole-robot COM, trunk axes, kg·m² (the x-z product is 6-7 % of Ixx:
// the trunk COM sits 13 mm ahead of the hips' midpoint).
Eigen::Matrix3d A1CompositeInertiaCrouch();
Eigen::Matrix3d A1CompositeInertiaStanding();
// Full trunk inertia about the trunk COM, trunk axes, kg·m² (the URDF's trunk link).
Eigen::Matrix3d A1TrunkInertia();
// The rounded whole-robot mass of the paper's Table I, kg (the URDF's sum is
// A1Parameters::total_mass, 12.453 kg).
inline constexpr double kA1PaperMass = 12.0;

// The SRB model with the whole-robot mass (A1Parameters::total_mass) and the chosen inertia,
// gravity (0, 0, -9.81).
srb::SrbModel<double> MakeA1SrbModel(A1SrbInertia inertia = A1SrbInertia::kCompositeCrouch);

}  // namespace caper::a1
