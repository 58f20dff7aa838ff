# Jump sideways up onto a 0.15 m box, 0.45 m to the left (+y), adapted from lateral_jump.yaml and
# lateral_jump_down.yaml (target z = 0.15 + 0.27). The box's near edge is at y = 0.225 m: the start
# left feet (y = 0.13) are 9.5 cm from it, the landing right feet (y = 0.45 - 0.13 = 0.32) 9.5 cm
# beyond it.
# Closer edges (2-4.5 cm margins at 0.3-0.35 m) plan but fall in closed loop: the trunk rolls
# left side down in flight and a left foot clips the box top early. It needs the 5 ms momentum
# transcription and the speed/effort fractions below; with the shipped tasks' settings it falls.
# Schedule: four legs, then flight.
name: box_up_sideways_15cm
description: "0.45 m sideways (to the left) onto a 0.15 m box; four legs, flight"
robot: a1
feet: [FR, FL, RR, RL]
start: {position: [0.0, 0.0, 0.27]}
target: {position: [0.0, 0.45, 0.42]}
platforms:
  - {name: box, center: [0.0, 0.725, 0.075], size: [1.0, 1.0, 0.15]}
schedule:
  - {name: four_legs, feet: [FR, FL, RR, RL], knots: 26, duration: [0.45, 0.8], initial: 0.55}
  - {name: flight, feet: [], knots: 18, duration: [0.3, 0.6], initial: 0.35}
total_time: [0.5, 1.4]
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
  pre_landing_knots: 20  # the last 0.1 s at 5 ms knots
  dt: 0.005
  momentum_transcription: true
  # Leave the feedback some of the joints' speed and effort: the plan sat on the 21 rad/s limit.
  speed_fraction: 0.85
  effort_fraction: 0.9
