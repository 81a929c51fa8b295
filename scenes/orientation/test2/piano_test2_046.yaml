# piano_test2_046: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000051: agent_radius=0.220 kind=room bar=1.083x0.253 aspect=4.281 corridor=0.816 room=1.638
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.103 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.123 m), carries it into the room (half side 0.819 m >= 0.719 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.692 m past it), where a bar at its start yaw (along x, 1.083 m long) overlaps the walls of the 0.816 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 230349 nodes expanded)
name: piano_test2_046
bounds: [-0.969, -0.969, 3.435, 2.829]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.985, 0.000]
object: {name: bar, shape: {box: [1.083, 0.253, 0.100]}, start: [2.054, 0.261], mass: 0.3}
goal: {center: [-0.000, 1.661], size: [0.796, 0.300]}
obstacles:
  - {shape: {box: [2.566, 0.100, 0.300]}, pose: [2.102, -0.458]}
  - {shape: {box: [2.566, 0.100, 0.300]}, pose: [2.102, 0.458]}
  - {shape: {box: [0.100, 0.816, 0.300]}, pose: [3.335, 0.000]}
  - {shape: {box: [0.100, 0.511, 0.300]}, pose: [0.869, -0.664]}
  - {shape: {box: [0.100, 0.511, 0.300]}, pose: [0.869, 0.664]}
  - {shape: {box: [1.838, 0.100, 0.300]}, pose: [-0.000, -0.869]}
  - {shape: {box: [0.100, 1.838, 0.300]}, pose: [-0.869, 0.000]}
  - {shape: {box: [0.511, 0.100, 0.300]}, pose: [0.664, 0.869]}
  - {shape: {box: [0.511, 0.100, 0.300]}, pose: [-0.664, 0.869]}
  - {shape: {box: [0.100, 1.860, 0.300]}, pose: [0.458, 1.749]}
  - {shape: {box: [0.100, 1.860, 0.300]}, pose: [-0.458, 1.749]}
  - {shape: {box: [1.016, 0.100, 0.300]}, pose: [-0.000, 2.729]}
