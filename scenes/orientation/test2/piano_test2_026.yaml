# piano_test2_026: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000030: agent_radius=0.190 kind=room bar=0.891x0.105 aspect=8.486 corridor=0.610 room=1.246
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.105 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.125 m), carries it into the room (half side 0.623 m >= 0.534 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.596 m past it), where a bar at its start yaw (along x, 0.891 m long) overlaps the walls of the 0.610 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 136166 nodes expanded)
name: piano_test2_026
bounds: [-2.575, -2.456, 0.773, 0.773]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-2.155, -0.000]
object: {name: bar, shape: {box: [0.891, 0.105, 0.100]}, start: [-1.350, 0.233], mass: 0.3}
goal: {center: [0.000, -1.369], size: [0.590, 0.300]}
obstacles:
  - {shape: {box: [1.902, 0.100, 0.300]}, pose: [-1.574, 0.355]}
  - {shape: {box: [1.902, 0.100, 0.300]}, pose: [-1.574, -0.355]}
  - {shape: {box: [0.100, 0.610, 0.300]}, pose: [-2.475, -0.000]}
  - {shape: {box: [0.100, 0.418, 0.300]}, pose: [-0.673, 0.514]}
  - {shape: {box: [0.100, 0.418, 0.300]}, pose: [-0.673, -0.514]}
  - {shape: {box: [1.446, 0.100, 0.300]}, pose: [0.000, 0.673]}
  - {shape: {box: [0.100, 1.446, 0.300]}, pose: [0.673, -0.000]}
  - {shape: {box: [0.418, 0.100, 0.300]}, pose: [-0.514, -0.673]}
  - {shape: {box: [0.418, 0.100, 0.300]}, pose: [0.514, -0.673]}
  - {shape: {box: [0.100, 1.683, 0.300]}, pose: [-0.355, -1.465]}
  - {shape: {box: [0.100, 1.683, 0.300]}, pose: [0.355, -1.465]}
  - {shape: {box: [0.810, 0.100, 0.300]}, pose: [0.000, -2.356]}
