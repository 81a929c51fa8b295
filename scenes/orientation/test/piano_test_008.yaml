# piano_test_008: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000009: agent_radius=0.130 kind=room bar=1.146x0.126 aspect=9.095 corridor=0.520 room=1.394
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.114 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.134 m), carries it into the room (half side 0.697 m >= 0.628 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.723 m past it), where a bar at its start yaw (along x, 1.146 m long) overlaps the walls of the 0.520 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 128571 nodes expanded)
name: piano_test_008
bounds: [-0.847, -2.702, 2.836, 0.847]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [2.476, -0.000]
object: {name: bar, shape: {box: [1.146, 0.126, 0.100]}, start: [1.603, 0.177], mass: 0.3}
goal: {center: [-0.000, -1.570], size: [0.500, 0.300]}
obstacles:
  - {shape: {box: [2.089, 0.100, 0.300]}, pose: [1.742, 0.310]}
  - {shape: {box: [2.089, 0.100, 0.300]}, pose: [1.742, -0.310]}
  - {shape: {box: [0.100, 0.520, 0.300]}, pose: [2.736, -0.000]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [0.747, 0.529]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [0.747, -0.529]}
  - {shape: {box: [1.594, 0.100, 0.300]}, pose: [-0.000, 0.747]}
  - {shape: {box: [0.100, 1.594, 0.300]}, pose: [-0.747, -0.000]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [0.529, -0.747]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [-0.529, -0.747]}
  - {shape: {box: [0.100, 1.855, 0.300]}, pose: [0.310, -1.625]}
  - {shape: {box: [0.100, 1.855, 0.300]}, pose: [-0.310, -1.625]}
  - {shape: {box: [0.720, 0.100, 0.300]}, pose: [-0.000, -2.602]}
