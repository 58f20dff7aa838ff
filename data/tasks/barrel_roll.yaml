# Barrel roll: one full roll (2 pi) about the body x axis off a 0.4 m box (paper §IV-B, Figs. 6
# and 8, Table II "barrel roll").
# A roll about +x tips the top of the body toward -y: the left feet (FL, RL) push first (an upward
# push at y > 0 gives +x torque) and lift off, and the right pair (FR, RR) pushes last, the side the
# robot rolls over. It lands on the ground at -y, beyond the box's right edge (y = -0.2 m): the
# start feet (y = +-0.13) are on the box, the landing feet are not.
# Schedule (§IV-A): four legs, right legs, flight. Paper's optimal timings: 0.51, 0.32, 0.35 s.
# Positions are of the whole-body COM (m), world frame, z up; the COM stands 0.27 m above the
# surface under the feet at the start and at landing. Rotations are unwrapped rotation vectors in
# the body frame. Knots: N_i ~ T_i / 0.02 s at the paper's optimal timings (Table II, 10 ms units);
# the duration bounds leave the optimizer room around them, and the initial guesses are round
# numbers, not the paper's answers.
name: barrel_roll
description: "a full roll about x off a 0.4 m box; four legs, right legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.67]}
target: {position: [0.0, -0.4, 0.27], rotation_vector_deg: [360.0, 0.0, 0.0]}
platforms:
  - {name: box, center: [0.0, 0.15, 0.2], size: [1.0, 0.7, 0.4]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 26, duration: [0.3, 0.8], initial: 0.5}
  # Two-leg phases at most 0.4 s: the trunk's rotation about the line through the two
  # stance feet is unactuated there, so the closed loop drifts from the plan the longer it lasts
  # (the barrel roll at 0.5 s lagged and fell; RESULTS.md, "The pipeline in closed loop").
  - {name: right_legs, feet: [FR, RR], knots: 16, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 18, duration: [0.2, 0.7], initial: 0.4}
total_time: [0.7, 2.0]
friction: 0.6
normal_force: [5.0, 250.0]
clearance: {body: 0.1, foot: 0.0}
# Foot workspaces of eq. (2c), body frame relative to the COM: the foot contact point under each
# hip (A1 hips at x = +-0.1805 m, y = +-(0.047 + 0.0838) m) at the nominal COM height 0.27 m; the
# 0.12 m radius covers the crouch (COM about 0.17 m above the feet) to a nearly extended leg.
foot_workspaces:
  - {foot: FR, center: [0.18, -0.13, -0.27], radius: 0.12}
  - {foot: FL, center: [0.18, 0.13, -0.27], radius: 0.12}
  - {foot: RR, center: [-0.18, -0.13, -0.27], radius: 0.12}
  - {foot: RL, center: [-0.18, 0.13, -0.27], radius: 0.12}
full_body:
  pre_landing_knots: 15
