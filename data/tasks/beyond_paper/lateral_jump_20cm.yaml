# Lateral jump 0.2 m to the left (+y) on flat ground (shorter than the shipped 0.3 m), adapted
# from lateral_jump.yaml. Schedule: four legs, then flight.
name: lateral_jump_20cm
description: "0.2 m sideways (to the left) on flat ground; four legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.2, 0.27]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  - {name: flight, feet: [], knots: 12, duration: [0.12, 0.5], initial: 0.25}
total_time: [0.45, 1.2]
friction: 0.6
# Like the paper's lateral jumps, the SRB cost weighs the touchdown's sideways speed
# (benchmarks/RESULTS.md, "Robustness").
weights: {touchdown_velocity: 0.5}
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
  pre_landing_knots: 10
