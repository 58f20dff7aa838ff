# A small spinning hop (45 degrees of yaw in place on flat ground; four legs, then flight): the
# reduced spin jump of the default test run's model ablation (apps/ablation, the paper's
# Fig. 3 on a cheap problem). Not one of the paper's jumps: data/tasks/spin_jump_90.yaml with
# half the turn and the forward hop's knots; the same schema and limits as data/tasks.
name: spin_hop
description: "45 degrees of yaw in place on flat ground; four legs, flight (the CI spin)"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.0, 0.27], rotation_vector_deg: [0.0, 0.0, 45.0]}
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
