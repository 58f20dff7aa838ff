# Side flip on flat ground: one full roll (2 pi) about the body x axis, adapted from
# barrel_roll.yaml but from flat ground instead of a 0.4 m box. As there, the left feet push first
# and lift off, the right pair pushes last, and it lands toward -y (0.3 m to the right).
# Schedule: four legs, right legs, flight; the flight is longer (higher) than the barrel roll's
# since there is no drop to gain time from.
name: side_flip_flat
description: "a full roll about x on flat ground; four legs, right legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, -0.3, 0.27], rotation_vector_deg: [360.0, 0.0, 0.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 26, duration: [0.3, 0.8], initial: 0.5}
  - {name: right_legs, feet: [FR, RR], knots: 16, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 25, duration: [0.3, 0.8], initial: 0.5}
total_time: [0.8, 2.0]
friction: 0.6
normal_force: [5.0, 250.0]
clearance: {body: 0.1, foot: 0.0}
# Foot workspaces of eq. (2c), as in the shipped tasks: the foot under each hip at COM height
# 0.27 m, radius 0.12 m.
foot_workspaces:
  - {foot: FR, center: [0.18, -0.13, -0.27], radius: 0.12}
  - {foot: FL, center: [0.18, 0.13, -0.27], radius: 0.12}
  - {foot: RR, center: [-0.18, -0.13, -0.27], radius: 0.12}
  - {foot: RL, center: [-0.18, 0.13, -0.27], radius: 0.12}
full_body:
  # The double barrel roll's momentum transcription at 5 ms knots: at 10 ms with eq. (4) as RNEA
  # the flight's angular momentum drifts and the closed loop comes down on its side.
  pre_landing_knots: 25  # the last 0.125 s at 5 ms knots
  dt: 0.005
  momentum_transcription: true
