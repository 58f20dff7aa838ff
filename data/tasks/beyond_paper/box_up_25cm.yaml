# Jump up onto a 0.25 m box, 0.5 m forward, adapted from forward_jump.yaml (target z = 0.25 + 0.27).
# The box's near edge is at x = 0.25 m: the start front feet (x = 0.18) are 7 cm before it and
# the landing rear feet (x = 0.5 - 0.18 = 0.32) 7 cm beyond it. Schedule: four legs, rear legs,
# flight.
name: box_up_25cm
description: "0.5 m forward onto a 0.25 m box; four legs, rear legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.5, 0.0, 0.52]}
platforms:
  - {name: box, center: [0.75, 0.0, 0.125], size: [1.0, 1.0, 0.25]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 25, duration: [0.3, 0.8], initial: 0.5}
  - {name: rear_legs, feet: [RR, RL], knots: 15, duration: [0.15, 0.4], initial: 0.3}
  - {name: flight, feet: [], knots: 20, duration: [0.15, 0.7], initial: 0.4}
total_time: [0.6, 1.9]
# Planned inside a cone of mu = 0.45 (the ground's nominal 0.6): 89 % under `caper robust`
# against 48 % at 0.6 and 27 % at 0.4 (benchmarks/RESULTS.md, "Robustness").
friction: 0.45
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
  # Planned at 85 % of the torque and 90 % of the speed limits: at the limits the plan left the
  # feedback no authority and a payload or weaker motors felled it (benchmarks/RESULTS.md,
  # "Robustness").
  # The forces at the foot centres, held in place: with the plant's rolling contact the feet
  # pass nearer the box's edge and catch it early in a quarter of the worlds (`caper robust`, 100
  # trials: 91 % against 73 %; benchmarks/RESULTS.md, "Robustness", the contact point).
  rolling_contact: false
  effort_fraction: 0.85
  speed_fraction: 0.9
  pre_landing_knots: 10
