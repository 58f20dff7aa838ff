# 135-degree spinning jump: 135 degrees of yaw (counterclockwise seen from above) in place on
# flat ground, adapted from spin_jump_90.yaml. Schedule: four legs, then flight; the flight gets a
# higher upper bound and more knots than the 90-degree spin, as it needs more time or more spin.
name: spin_jump_135
description: "135 degrees of yaw in place on flat ground; four legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.0, 0.27], rotation_vector_deg: [0.0, 0.0, 135.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 28, duration: [0.3, 0.8], initial: 0.5}
  - {name: flight, feet: [], knots: 20, duration: [0.15, 0.6], initial: 0.35}
total_time: [0.5, 1.5]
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
  # their plans than on the momentum balance's, though their flights drift in angular momentum
  # (`caper robust`, 100 trials: 100 % against 19 %, 62 % with the plant's rolling contact, and
  # 10 % on these rows with it; benchmarks/RESULTS.md, "Robustness", the contact point).
  momentum_transcription: false
  rolling_contact: false
  pre_landing_knots: 10
