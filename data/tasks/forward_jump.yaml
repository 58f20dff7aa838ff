# Forward jump: 0.6 m forward on flat ground (paper §IV-B, Figs. 4-5: optimal against hand-picked
# timings). Table II has no row for it; the knots follow the diagonal jump's timings.
# Schedule (§IV-B): four legs, rear legs, flight.
# Positions are of the whole-body COM (m), world frame, z up; the COM stands 0.27 m above the
# surface under the feet at the start and at landing. Rotations are unwrapped rotation vectors in
# the body frame. Knots: N_i ~ T_i / 0.02 s at the paper's optimal timings (Table II, 10 ms units);
# the duration bounds leave the optimizer room around them, and the initial guesses are round
# numbers, not the paper's answers.
name: forward_jump
description: "0.6 m forward on flat ground; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.6, 0.0, 0.27]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  # Two-leg phases at most 0.4 s: the trunk's rotation about the line through the two
  # stance feet is unactuated there, so the closed loop drifts from the plan the longer it lasts
  # (the barrel roll at 0.5 s lagged and fell; RESULTS.md, "The pipeline in closed loop").
  - {name: rear_legs, feet: [RR, RL], knots: 15, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 15, duration: [0.15, 0.6], initial: 0.3}
total_time: [0.6, 1.9]
# Planned inside a cone of mu = 0.45, narrower than the nominal ground's 0.6, and at 85 % of the
# torque and 90 % of the speed limits: at mu 0.6 to the edge of the cone the feet slipped in the
# push on ground of mu 0.4-0.5, and at the limits a payload left the feedback no authority
# (benchmarks/RESULTS.md, "Robustness").
friction: 0.45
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
  effort_fraction: 0.85
  speed_fraction: 0.9
  pre_landing_knots: 10
