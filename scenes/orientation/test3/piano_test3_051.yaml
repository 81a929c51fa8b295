# piano_test3_051: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000056: agent_radius=0.240 kind=room bar=1.066x0.261 aspect=4.084 corridor=0.887 room=1.608
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.126 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.146 m), carries it into the room (half side 0.804 m >= 0.731 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.683 m past it), where a bar at its start yaw (along x, 1.066 m long) overlaps the walls of the 0.887 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 224992 nodes expanded)
name: piano_test3_051
bounds: [-3.014, -0.954, 0.954, 2.667]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-2.544, 0.000]
object: {name: bar, shape: {box: [1.066, 0.261, 0.100]}, start: [-1.601, -0.293], mass: 0.3}
goal: {center: [0.000, 1.637], size: [0.867, 0.300]}
obstacles:
  - {shape: {box: [2.160, 0.100, 0.300]}, pose: [-1.884, -0.494]}
  - {shape: {box: [2.160, 0.100, 0.300]}, pose: [-1.884, 0.494]}
  - {shape: {box: [0.100, 0.887, 0.300]}, pose: [-2.914, 0.000]}
  - {shape: {box: [0.100, 0.461, 0.300]}, pose: [-0.854, -0.674]}
  - {shape: {box: [0.100, 0.461, 0.300]}, pose: [-0.854, 0.674]}
  - {shape: {box: [1.808, 0.100, 0.300]}, pose: [0.000, -0.854]}
  - {shape: {box: [0.100, 1.808, 0.300]}, pose: [0.854, 0.000]}
  - {shape: {box: [0.461, 0.100, 0.300]}, pose: [-0.674, 0.854]}
  - {shape: {box: [0.461, 0.100, 0.300]}, pose: [0.674, 0.854]}
  - {shape: {box: [0.100, 1.713, 0.300]}, pose: [-0.494, 1.661]}
  - {shape: {box: [0.100, 1.713, 0.300]}, pose: [0.494, 1.661]}
  - {shape: {box: [1.087, 0.100, 0.300]}, pose: [0.000, 2.567]}
