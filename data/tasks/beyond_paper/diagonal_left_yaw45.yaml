# Diagonal jump to the front-left with yaw: [x, y, yaw] = [0.3 m, +0.2 m, +45 deg] on flat ground,
# adapted from diagonal_jump.yaml (which goes to the front-right, [0.4, -0.3, 45]).
# Schedule: four legs, rear legs, flight.
name: diagonal_left_yaw45
description: "[x, y, yaw] = [0.3 m, 0.2 m, 45 deg] on flat ground; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.3, 0.2, 0.27], rotation_vector_deg: [0.0, 0.0, 45.0]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 27, duration: [0.3, 0.8], initial: 0.5}
  - {name: rear_legs, feet: [RR, RL], knots: 15, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 17, duration: [0.15, 0.5], initial: 0.3}
total_time: [0.6, 1.8]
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
  effort_fraction: 0.85
  speed_fraction: 0.9
  pre_landing_knots: 10
