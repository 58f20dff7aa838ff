# Jump forward down off a 0.2 m box, adapted from forward_jump.yaml and lateral_jump_down.yaml.
# The box's front edge is at x = 0.25 m: the start front feet (x = 0.18) are 7 cm behind it.
# 0.6 m forward puts the landing rear feet at x = 0.42, 17 cm beyond the edge.
# Tries: 0.3 m forward cannot be written (the landing rear feet, x = 0.12, would be behind the
# start front feet, x = 0.18: no box edge separates them). At 0.5 m (rear feet 7 cm beyond the
# edge) the full-body problem was infeasible with pre_landing_knots 12 and 6: moving forward at
# ~1.4 m/s with the legs frozen in the landing pose, the rear feet pass through the box's corner
# (as lateral_jump_down.yaml's note describes for 0.3 m sideways).
# Schedule: four legs, rear legs, flight.
name: box_down_forward_20cm
description: "0.6 m forward off a 0.2 m box; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.47]}
target: {position: [0.6, 0.0, 0.27]}
platforms:
  - {name: box, center: [-0.25, 0.0, 0.1], size: [1.0, 1.0, 0.2]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  - {name: rear_legs, feet: [RR, RL], knots: 15, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 18, duration: [0.15, 0.6], initial: 0.35}
total_time: [0.6, 1.9]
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
  # The Newton-Euler base rows with the forces at the foot centres: this jump lands more often on
  # their plans than on any with the plant's rolling contact, though their flights drift in
  # angular momentum (`caper robust`, 100 trials: 64 % against 11 % on these rows and 7 % on the
  # momentum balance's, each rolling, a knee down on landing; benchmarks/RESULTS.md,
  # "Robustness", the contact point).
  momentum_transcription: false
  rolling_contact: false
  pre_landing_knots: 10
