# piano_test_005: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000005: agent_radius=0.180 kind=room bar=0.945x0.103 aspect=9.175 corridor=0.614 room=1.362
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.131 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.151 m), carries it into the room (half side 0.681 m >= 0.551 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.623 m past it), where a bar at its start yaw (along x, 0.945 m long) overlaps the walls of the 0.614 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 175828 nodes expanded)
name: piano_test_005
bounds: [-0.831, -0.831, 3.132, 2.577]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.722, 0.000]
object: {name: bar, shape: {box: [0.945, 0.103, 0.100]}, start: [1.900, 0.236], mass: 0.3}
goal: {center: [-0.000, 1.454], size: [0.594, 0.300]}
obstacles:
  - {shape: {box: [2.401, 0.100, 0.300]}, pose: [1.882, -0.357]}
  - {shape: {box: [2.401, 0.100, 0.300]}, pose: [1.882, 0.357]}
  - {shape: {box: [0.100, 0.614, 0.300]}, pose: [3.032, 0.000]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.731, -0.544]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.731, 0.544]}
  - {shape: {box: [1.562, 0.100, 0.300]}, pose: [-0.000, -0.731]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [-0.731, 0.000]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [0.544, 0.731]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [-0.544, 0.731]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [0.357, 1.554]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [-0.357, 1.554]}
  - {shape: {box: [0.814, 0.100, 0.300]}, pose: [-0.000, 2.477]}
