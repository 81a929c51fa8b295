# piano_test_003: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000003: agent_radius=0.160 kind=room bar=0.854x0.137 aspect=6.234 corridor=0.555 room=1.286
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.078 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.098 m), carries it into the room (half side 0.643 m >= 0.520 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.577 m past it), where a bar at its start yaw (along x, 0.854 m long) overlaps the walls of the 0.555 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 152599 nodes expanded)
name: piano_test_003
bounds: [-2.886, -2.416, 0.793, 0.793]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.496, -0.000]
object: {name: bar, shape: {box: [0.854, 0.137, 0.100]}, start: [-1.739, 0.189], mass: 0.3}
goal: {center: [0.000, -1.370], size: [0.535, 0.300]}
obstacles:
  - {shape: {box: [2.193, 0.100, 0.300]}, pose: [-1.740, 0.328]}
  - {shape: {box: [2.193, 0.100, 0.300]}, pose: [-1.740, -0.328]}
  - {shape: {box: [0.100, 0.555, 0.300]}, pose: [-2.786, -0.000]}
  - {shape: {box: [0.100, 0.465, 0.300]}, pose: [-0.693, 0.510]}
  - {shape: {box: [0.100, 0.465, 0.300]}, pose: [-0.693, -0.510]}
  - {shape: {box: [1.486, 0.100, 0.300]}, pose: [0.000, 0.693]}
  - {shape: {box: [0.100, 1.486, 0.300]}, pose: [0.693, -0.000]}
  - {shape: {box: [0.465, 0.100, 0.300]}, pose: [-0.510, -0.693]}
  - {shape: {box: [0.465, 0.100, 0.300]}, pose: [0.510, -0.693]}
  - {shape: {box: [0.100, 1.623, 0.300]}, pose: [-0.328, -1.455]}
  - {shape: {box: [0.100, 1.623, 0.300]}, pose: [0.328, -1.455]}
  - {shape: {box: [0.755, 0.100, 0.300]}, pose: [0.000, -2.316]}
