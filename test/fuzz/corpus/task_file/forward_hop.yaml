# A small forward hop (0.2 m on flat ground; four legs, then flight): the reduced jump the default
# test run takes through `caper run`, so that CI exercises the whole pipeline in about a minute.
# Not one of the paper's jumps; the same schema and limits as data/tasks.
name: forward_hop
description: "0.2 m forward on flat ground; four legs, flight (the CI jump)"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.2, 0.0, 0.27]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 15, duration: [0.3, 0.6], initial: 0.4}
  - {name: flight, feet: [], knots: 8, duration: [0.15, 0.3], initial: 0.2}
total_time: [0.45, 0.9]
friction: 0.6
normal_force: [5.0, 250.0]
clearance: {body: 0.1, foot: 0.0}
foot_workspaces:
  - {foot: FR, center: [0.18, -0.13, -0.27], radius: 0.12}
  - {foot: FL, center: [0.18, 0.13, -0.27], radius: 0.12}
  - {foot: RR, center: [-0.18, -0.13, -0.27], radius: 0.12}
  - {foot: RL, center: [-0.18, 0.13, -0.27], radius: 0.12}
full_body:
  pre_landing_knots: 8
