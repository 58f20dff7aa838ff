# Double backflip: two full backward flips (-4 pi about the body y axis: nose up first) off a 2 m
# box (paper Fig. 6, Table II "double backflip"). The front legs push first and lift off, the rear
# pair pushes last; the robot lands on the ground behind the box's rear edge (x = -0.25 m): the
# start feet (x = +-0.18) are on the box, the landing feet (x = -0.78 .. -0.42) are not.
# Schedule (§IV-A): four legs, rear legs, flight. Paper's optimal timings: 0.50, 0.33, 0.69 s.
# Positions are of the whole-body COM (m), world frame, z up; the COM stands 0.27 m above the
# surface under the feet at the start and at landing. Rotations are unwrapped rotation vectors in
# the body frame. Knots: N_i ~ T_i / 0.02 s at the paper's optimal timings (Table II, 10 ms units);
# the duration bounds leave the optimizer room around them, and the initial guesses are round
# numbers, not the paper's answers.
name: double_backflip
description: "two backflips off a 2 m box; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 2.27]}
target: {position: [-0.6, 0.0, 0.27], rotation_vector_deg: [0.0, -720.0, 0.0]}
platforms:
  - {name: box, center: [0.25, 0.0, 1.0], size: [1.0, 1.0, 2.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  # Two-leg phases at most 0.4 s: the trunk's rotation about the line through the two
  # stance feet is unactuated there, so the closed loop drifts from the plan the longer it lasts
  # (the barrel roll at 0.5 s lagged and fell; RESULTS.md, "The pipeline in closed loop").
  - {name: rear_legs, feet: [RR, RL], knots: 17, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 35, duration: [0.4, 1.0], initial: 0.7}
total_time: [1.0, 2.4]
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
  pre_landing_knots: 30  # a: at 5 ms knots the last 0.15 s
  # As the double barrel roll: at 10 ms with (4) as RNEA the closed loop catches the box at
  # 1.80 s, mid-flip; at 5 ms with the momentum transcription it completes both flips and meets
  # the ground at the plan's end, the landing RESULTS.md ("The double backflip's landing") shows
  # to be beyond the A1's legs. (The momentum transcription at 10 ms does not converge in 1000
  # iterations.)
  dt: 0.005
  momentum_transcription: true
  # The forces at the foot centres: with the plant's rolling contact the plan obeys every physics
  # bound, but the closed loop leaves the box 0.17 m/s slow backwards and catches its edge at
  # 1.8 s, mid-flip; at the centres it completes both flips (RESULTS.md, "The double backflip's
  # landing").
  rolling_contact: false
