# piano_test3_047: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000052: agent_radius=0.230 kind=room bar=0.831x0.181 aspect=4.591 corridor=0.722 room=1.408
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.061 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.081 m), carries it into the room (half side 0.704 m >= 0.584 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.566 m past it), where a bar at its start yaw (along x, 0.831 m long) overlaps the walls of the 0.722 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 185098 nodes expanded)
name: piano_test3_047
bounds: [-0.854, -0.854, 2.926, 2.473]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.466, 0.000]
object: {name: bar, shape: {box: [0.831, 0.181, 0.100]}, start: [1.650, -0.250], mass: 0.3}
goal: {center: [-0.000, 1.420], size: [0.702, 0.300]}
obstacles:
  - {shape: {box: [2.172, 0.100, 0.300]}, pose: [1.790, -0.411]}
  - {shape: {box: [2.172, 0.100, 0.300]}, pose: [1.790, 0.411]}
  - {shape: {box: [0.100, 0.722, 0.300]}, pose: [2.826, 0.000]}
  - {shape: {box: [0.100, 0.443, 0.300]}, pose: [0.754, -0.583]}
  - {shape: {box: [0.100, 0.443, 0.300]}, pose: [0.754, 0.583]}
  - {shape: {box: [1.608, 0.100, 0.300]}, pose: [-0.000, -0.754]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [-0.754, 0.000]}
  - {shape: {box: [0.443, 0.100, 0.300]}, pose: [0.583, 0.754]}
  - {shape: {box: [0.443, 0.100, 0.300]}, pose: [-0.583, 0.754]}
  - {shape: {box: [0.100, 1.619, 0.300]}, pose: [0.411, 1.514]}
  - {shape: {box: [0.100, 1.619, 0.300]}, pose: [-0.411, 1.514]}
  - {shape: {box: [0.922, 0.100, 0.300]}, pose: [-0.000, 2.373]}
