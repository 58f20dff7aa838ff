# Backflip on flat ground: one full backward flip (-2 pi about the body y axis: nose up first, the
# sign convention of double_backflip.yaml), adapted from double_backflip.yaml. The front legs push
# first and lift off, the rear pair pushes last; it lands 0.2 m behind the start.
# Schedule: four legs, rear legs, flight; from flat ground the flight must be long (high) enough
# for the whole turn.
name: backflip_flat
description: "one backflip on flat ground; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [-0.2, 0.0, 0.27], rotation_vector_deg: [0.0, -360.0, 0.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  - {name: rear_legs, feet: [RR, RL], knots: 17, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 25, duration: [0.3, 0.8], initial: 0.5}
total_time: [0.8, 2.0]
# Planned inside a cone of mu = 0.4, the least friction it should land on, and at 85 % of the
# torque and 90 % of the speed limits, so that slippery ground and a payload leave the feedback
# room (benchmarks/RESULTS.md, "Robustness").
friction: 0.4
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
  # The Newton-Euler base rows with the forces at the foot centres: this jump lands more often on
  # their plans than on the momentum balance's with the plant's rolling contact, though their
  # flights drift in angular momentum (`caper robust`, 100 trials: 82 % against 75 %, and 49 % on
  # these rows with the rolling contact; benchmarks/RESULTS.md, "Robustness", the contact point).
  momentum_transcription: false
  rolling_contact: false
  effort_fraction: 0.85
  speed_fraction: 0.9
  pre_landing_knots: 15
