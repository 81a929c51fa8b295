# piano_test_030: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000035: agent_radius=0.180 kind=room bar=0.849x0.118 aspect=7.195 corridor=0.625 room=1.204
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.127 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.147 m), carries it into the room (half side 0.602 m >= 0.519 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.575 m past it), where a bar at its start yaw (along x, 0.849 m long) overlaps the walls of the 0.625 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 121855 nodes expanded)
name: piano_test_030
bounds: [-0.752, -2.551, 2.586, 0.752]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.176, -0.000]
object: {name: bar, shape: {box: [0.849, 0.118, 0.100]}, start: [1.402, -0.234], mass: 0.3}
goal: {center: [-0.000, -1.327], size: [0.605, 0.300]}
obstacles:
  - {shape: {box: [1.934, 0.100, 0.300]}, pose: [1.569, 0.363]}
  - {shape: {box: [1.934, 0.100, 0.300]}, pose: [1.569, -0.363]}
  - {shape: {box: [0.100, 0.625, 0.300]}, pose: [2.486, -0.000]}
  - {shape: {box: [0.100, 0.389, 0.300]}, pose: [0.652, 0.507]}
  - {shape: {box: [0.100, 0.389, 0.300]}, pose: [0.652, -0.507]}
  - {shape: {box: [1.404, 0.100, 0.300]}, pose: [-0.000, 0.652]}
  - {shape: {box: [0.100, 1.404, 0.300]}, pose: [-0.652, -0.000]}
  - {shape: {box: [0.389, 0.100, 0.300]}, pose: [0.507, -0.652]}
  - {shape: {box: [0.389, 0.100, 0.300]}, pose: [-0.507, -0.652]}
  - {shape: {box: [0.100, 1.799, 0.300]}, pose: [0.363, -1.501]}
  - {shape: {box: [0.100, 1.799, 0.300]}, pose: [-0.363, -1.501]}
  - {shape: {box: [0.825, 0.100, 0.300]}, pose: [-0.000, -2.451]}
