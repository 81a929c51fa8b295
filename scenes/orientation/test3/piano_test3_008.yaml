# piano_test3_008: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000009: agent_radius=0.110 kind=room bar=0.608x0.113 aspect=5.381 corridor=0.470 room=0.920
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.117 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.137 m), carries it into the room (half side 0.460 m >= 0.377 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.454 m past it), where a bar at its start yaw (along x, 0.608 m long) overlaps the walls of the 0.470 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 80779 nodes expanded)
name: piano_test3_008
bounds: [-0.610, -0.610, 2.320, 2.058]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.980, 0.000]
object: {name: bar, shape: {box: [0.608, 0.113, 0.100]}, start: [1.396, -0.159], mass: 0.3}
goal: {center: [-0.000, 1.064], size: [0.450, 0.300]}
obstacles:
  - {shape: {box: [1.810, 0.100, 0.300]}, pose: [1.365, -0.285]}
  - {shape: {box: [1.810, 0.100, 0.300]}, pose: [1.365, 0.285]}
  - {shape: {box: [0.100, 0.470, 0.300]}, pose: [2.220, 0.000]}
  - {shape: {box: [0.100, 0.325, 0.300]}, pose: [0.510, -0.398]}
  - {shape: {box: [0.100, 0.325, 0.300]}, pose: [0.510, 0.398]}
  - {shape: {box: [1.120, 0.100, 0.300]}, pose: [-0.000, -0.510]}
  - {shape: {box: [0.100, 1.120, 0.300]}, pose: [-0.510, 0.000]}
  - {shape: {box: [0.325, 0.100, 0.300]}, pose: [0.398, 0.510]}
  - {shape: {box: [0.325, 0.100, 0.300]}, pose: [-0.398, 0.510]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [0.285, 1.184]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [-0.285, 1.184]}
  - {shape: {box: [0.670, 0.100, 0.300]}, pose: [-0.000, 1.958]}
