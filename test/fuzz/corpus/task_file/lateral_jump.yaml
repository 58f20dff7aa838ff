# Lateral jump: 0.3 m to the left (+y) on flat ground (paper §IV-A, Table II "lateral jump 30cm").
# Schedule (§IV-A): four legs, then flight. Paper's optimal timings: 0.50 s, 0.28 s.
# Positions are of the whole-body COM (m), world frame, z up; the COM stands 0.27 m above the
# surface under the feet at the start and at landing. Rotations are unwrapped rotation vectors in
# the body frame. Knots: N_i ~ T_i / 0.02 s at the paper's optimal timings (Table II, 10 ms units);
# the duration bounds leave the optimizer room around them, and the initial guesses are round
# numbers, not the paper's answers.
name: lateral_jump
description: "0.3 m sideways (to the left) on flat ground; four legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.3, 0.27]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  - {name: flight, feet: [], knots: 14, duration: [0.15, 0.5], initial: 0.3}
total_time: [0.5, 1.2]
friction: 0.6
normal_force: [5.0, 250.0]
clearance: {body: 0.1, foot: 0.0}
# A sideways touchdown is braked only by friction under feet that must not trip, so the SRB cost
# also weighs the touchdown's horizontal speed (weights.touchdown_velocity, not in eq. (2)): the
# flight comes out longer and the robot lands slower sideways (benchmarks/RESULTS.md,
# "Robustness").
weights: {touchdown_velocity: 0.5}
# Foot workspaces of eq. (2c), body frame relative to the COM: the foot contact point under each
# hip (A1 hips at x = +-0.1805 m, y = +-(0.047 + 0.0838) m) at the nominal COM height 0.27 m; the
# 0.12 m radius covers the crouch (COM about 0.17 m above the feet) to a nearly extended leg.
foot_workspaces:
  - {foot: FR, center: [0.18, -0.13, -0.27], radius: 0.12}
  - {foot: FL, center: [0.18, 0.13, -0.27], radius: 0.12}
  - {foot: RR, center: [-0.18, -0.13, -0.27], radius: 0.12}
  - {foot: RL, center: [-0.18, 0.13, -0.27], radius: 0.12}
full_body:
  pre_landing_knots: 10  # a of §II-C, in 10 ms steps: the last 0.1 s at the landing posture
