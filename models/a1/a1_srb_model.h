#pragma once

#include <array>

#include <Eigen/Core>

#include "models/srb/srb_model.h"

namespace caper::a1 {

// Single-rigid-body stand-ins for the A1 of data/robots/a1/a1.urdf (4.713 kg trunk, 12.453 kg
// total).
//
// The SRB inertia of choice is the composite inertia of the whole robot about its COM at a nominal
// pose: multibody::CompositeRigidBodyInertia of the multibody A1 (a1.urdf, loaded once and cached
// on first use; thread-safe) with every leg at the pose, in trunk axes. At the crouch that is
// about diag(0.111, 0.361, 0.422) kg·m², 1-2 % below the values tabulated for the unitree_mujoco
// A1, whose hips sit a few mm further out (test/models/a1/a1_srb_model_test.cc recomputes it from
// the URDF's links independently). The trunk-only inertia, 6-7x smaller, is what many A1 MPC codes
// and the paper's Table I use.
enum class A1SrbInertia {
  kCompositeCrouch,    // legs at (0, 1.2566, -2.355), the pre-jump crouch
  kCompositeStanding,  // legs at (0, 0.9, -1.8)
  kTrunkOnly,          // the 4.713 kg trunk alone (Table I: 0.017, 0.056, 0.065)
};

// Composite inertia about the whole-robot COM, trunk axes, kg·m² (the x-z product is 6-7 % of Ixx:
// the trunk COM sits 13 mm ahead of the hips' midpoint), at A1Parameters::crouch_leg_pose and
// standing_leg_pose; computed from the URDF (first call) and cached.
Eigen::Matrix3d A1CompositeInertiaCrouch();
Eigen::Matrix3d A1CompositeInertiaStanding();
// The same for any leg pose (hip, thigh, calf, the same for every leg), and the whole-robot COM in
// the trunk frame, m.
Eigen::Matrix3d A1CompositeInertia(const std::array<double, 3>& leg_pose);
Eigen::Vector3d A1CompositeCom(const std::array<double, 3>& leg_pose);
// Full trunk inertia about the trunk COM, trunk axes, kg·m² (the URDF's trunk link).
Eigen::Matrix3d A1TrunkInertia();
// The rounded whole-robot mass of the paper's Table I, kg (the URDF's sum is
// A1Parameters::total_mass, 12.453 kg).
inline constexpr double kA1PaperMass = 12.0;

// The SRB model with the whole-robot mass (A1Parameters::total_mass) and the chosen inertia,
// gravity (0, 0, -9.81).
srb::SrbModel<double> MakeA1SrbModel(A1SrbInertia inertia = A1SrbInertia::kCompositeCrouch);

}  // namespace caper::a1
