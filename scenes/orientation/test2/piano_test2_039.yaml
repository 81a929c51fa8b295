# piano_test2_039: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000043: agent_radius=0.230 kind=room bar=1.117x0.167 aspect=6.689 corridor=0.730 room=1.526
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.083 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.103 m), carries it into the room (half side 0.763 m >= 0.685 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.709 m past it), where a bar at its start yaw (along x, 1.117 m long) overlaps the walls of the 0.730 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 181319 nodes expanded)
name: piano_test2_039
bounds: [-0.913, -2.783, 3.475, 0.913]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [3.015, -0.000]
object: {name: bar, shape: {box: [1.117, 0.167, 0.100]}, start: [2.057, 0.261], mass: 0.3}
goal: {center: [-0.000, -1.622], size: [0.710, 0.300]}
obstacles:
  - {shape: {box: [2.662, 0.100, 0.300]}, pose: [2.094, 0.415]}
  - {shape: {box: [2.662, 0.100, 0.300]}, pose: [2.094, -0.415]}
  - {shape: {box: [0.100, 0.730, 0.300]}, pose: [3.375, -0.000]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [0.813, 0.614]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [0.813, -0.614]}
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [-0.000, 0.813]}
  - {shape: {box: [0.100, 1.726, 0.300]}, pose: [-0.813, -0.000]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [0.614, -0.813]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [-0.614, -0.813]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [0.415, -1.698]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [-0.415, -1.698]}
  - {shape: {box: [0.930, 0.100, 0.300]}, pose: [-0.000, -2.683]}
