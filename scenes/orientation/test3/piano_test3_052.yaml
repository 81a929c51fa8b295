# piano_test3_052: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000057: agent_radius=0.170 kind=room bar=0.854x0.125 aspect=6.832 corridor=0.608 room=1.246
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.123 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.143 m), carries it into the room (half side 0.623 m >= 0.519 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.577 m past it), where a bar at its start yaw (along x, 0.854 m long) overlaps the walls of the 0.608 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 138390 nodes expanded)
name: piano_test3_052
bounds: [-2.585, -2.320, 0.773, 0.773]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.185, -0.000]
object: {name: bar, shape: {box: [0.854, 0.125, 0.100]}, start: [-1.418, -0.222], mass: 0.3}
goal: {center: [0.000, -1.350], size: [0.588, 0.300]}
obstacles:
  - {shape: {box: [1.912, 0.100, 0.300]}, pose: [-1.579, 0.354]}
  - {shape: {box: [1.912, 0.100, 0.300]}, pose: [-1.579, -0.354]}
  - {shape: {box: [0.100, 0.608, 0.300]}, pose: [-2.485, -0.000]}
  - {shape: {box: [0.100, 0.419, 0.300]}, pose: [-0.673, 0.514]}
  - {shape: {box: [0.100, 0.419, 0.300]}, pose: [-0.673, -0.514]}
  - {shape: {box: [1.446, 0.100, 0.300]}, pose: [0.000, 0.673]}
  - {shape: {box: [0.100, 1.446, 0.300]}, pose: [0.673, -0.000]}
  - {shape: {box: [0.419, 0.100, 0.300]}, pose: [-0.514, -0.673]}
  - {shape: {box: [0.419, 0.100, 0.300]}, pose: [0.514, -0.673]}
  - {shape: {box: [0.100, 1.547, 0.300]}, pose: [-0.354, -1.397]}
  - {shape: {box: [0.100, 1.547, 0.300]}, pose: [0.354, -1.397]}
  - {shape: {box: [0.808, 0.100, 0.300]}, pose: [0.000, -2.220]}
