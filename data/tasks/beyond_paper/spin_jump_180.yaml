# 180-degree spinning jump: 180 degrees of yaw (counterclockwise seen from above) in place on
# flat ground, adapted from spin_jump_90.yaml. Schedule: four legs, then flight; the flight gets a
# higher upper bound and more knots than the 90-degree spin, as it needs more time or more spin.
name: spin_jump_180
description: "180 degrees of yaw in place on flat ground; four legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.0, 0.27], rotation_vector_deg: [0.0, 0.0, 180.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 28, duration: [0.3, 0.8], initial: 0.5}
  - {name: flight, feet: [], knots: 22, duration: [0.15, 0.7], initial: 0.4}
total_time: [0.5, 1.5]
# Planned inside a cone of mu = 0.4, the least friction it should land on (benchmarks/
# RESULTS.md, "Robustness"); the effort and speed margins of other tasks left no nominal landing.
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
  # The double flips' momentum transcription at 5 ms knots keeps the flight's momentum: at 10 ms
  # with eq. (4) as RNEA the flight is not ballistic and the closed loop falls on its side.
  pre_landing_knots: 20  # the last 0.1 s at 5 ms knots
  dt: 0.005
  momentum_transcription: true
