# Double barrel roll: two full rolls (4 pi) about the body x axis off a 0.9 m box (paper Fig. 1,
# §IV-B, Table II "double barrel roll").
# A roll about +x tips the top of the body toward -y: the left feet (FL, RL) push first (an upward
# push at y > 0 gives +x torque) and lift off, and the right pair (FR, RR) pushes last, the side the
# robot rolls over. It lands on the ground at -y, 0.6 m beyond the box's right edge (y = -0.2 m):
# the start feet (y = +-0.13) are on the box, the landing feet are not. (The paper gives no
# distance. With the full-body settings below, 0.5 and 0.6 m beyond the edge land in closed loop,
# 0.3 and 0.4 m do not: the feet sweep past the box's corner mid-flip. RESULTS.md, "The pipeline
# in closed loop".)
# Schedule (§IV-A): four legs, right legs, flight. Paper's optimal timings: 0.52, 0.34, 0.55 s.
# Positions are of the whole-body COM (m), world frame, z up; the COM stands 0.27 m above the
# surface under the feet at the start and at landing. Rotations are unwrapped rotation vectors in
# the body frame. Knots: N_i ~ T_i / 0.02 s at the paper's optimal timings (Table II, 10 ms units);
# the duration bounds leave the optimizer room around them, and the initial guesses are round
# numbers, not the paper's answers.
name: double_barrel_roll
description: "two full rolls about x off a 0.9 m box; four legs, right legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 1.17]}
target: {position: [0.0, -0.8, 0.27], rotation_vector_deg: [720.0, 0.0, 0.0]}
platforms:
  - {name: box, center: [0.0, 0.15, 0.45], size: [1.0, 0.7, 0.9]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 26, duration: [0.3, 0.8], initial: 0.5}
  # Two-leg phases at most 0.4 s: the trunk's rotation about the line through the two
  # stance feet is unactuated there, so the closed loop drifts from the plan the longer it lasts
  # (the barrel roll at 0.5 s lagged and fell; RESULTS.md, "The pipeline in closed loop").
  - {name: right_legs, feet: [FR, RR], knots: 17, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 28, duration: [0.3, 0.9], initial: 0.55}
total_time: [0.9, 2.2]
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
  pre_landing_knots: 25  # a: at 5 ms knots the last 0.125 s (measured so)
  # The last push turns the roll rate from 5 to 17 rad/s in 40 ms. At 10 ms knots with (4) as
  # RNEA at knot k the plan's momentum does not follow its own forces there (RESULTS.md, "The
  # double barrel roll's sideways impulse"), and the closed loop under-rotates by ~50° and lands
  # on its side; with the momentum-balance transcription at 5 ms knots it lands.
  dt: 0.005
  # Faster and looser (RESULTS.md, "The pipeline in closed loop", "Knot steps per phase"): dt: 0.01
  # with phase_dt: {right_legs: 0.005} and pre_landing_knots: 13 solves in 56 % of the time (213
  # knots) and lands 0.087 m off the target; the uniform 5 ms keeps the margin to the 0.1 m test.
  momentum_transcription: true
