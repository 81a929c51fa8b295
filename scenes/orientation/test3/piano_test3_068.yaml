# piano_test3_068: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000075: agent_radius=0.190 kind=room bar=0.778x0.085 aspect=9.153 corridor=0.614 room=1.056
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.129 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.149 m), carries it into the room (half side 0.528 m >= 0.476 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.539 m past it), where a bar at its start yaw (along x, 0.778 m long) overlaps the walls of the 0.614 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 98802 nodes expanded)
name: piano_test3_068
bounds: [-2.825, -2.420, 0.678, 0.678]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-2.405, -0.000]
object: {name: bar, shape: {box: [0.778, 0.085, 0.100]}, start: [-1.656, 0.245], mass: 0.3}
goal: {center: [0.000, -1.217], size: [0.594, 0.300]}
obstacles:
  - {shape: {box: [2.247, 0.100, 0.300]}, pose: [-1.652, 0.357]}
  - {shape: {box: [2.247, 0.100, 0.300]}, pose: [-1.652, -0.357]}
  - {shape: {box: [0.100, 0.614, 0.300]}, pose: [-2.725, -0.000]}
  - {shape: {box: [0.100, 0.321, 0.300]}, pose: [-0.578, 0.468]}
  - {shape: {box: [0.100, 0.321, 0.300]}, pose: [-0.578, -0.468]}
  - {shape: {box: [1.256, 0.100, 0.300]}, pose: [0.000, 0.578]}
  - {shape: {box: [0.100, 1.256, 0.300]}, pose: [0.578, -0.000]}
  - {shape: {box: [0.321, 0.100, 0.300]}, pose: [-0.468, -0.578]}
  - {shape: {box: [0.321, 0.100, 0.300]}, pose: [0.468, -0.578]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [-0.357, -1.399]}
  - {shape: {box: [0.100, 1.742, 0.300]}, pose: [0.357, -1.399]}
  - {shape: {box: [0.814, 0.100, 0.300]}, pose: [0.000, -2.320]}
