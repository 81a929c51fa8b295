# piano_test3_036: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000039: agent_radius=0.220 kind=room bar=0.973x0.149 aspect=6.530 corridor=0.738 room=1.348
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.129 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.149 m), carries it into the room (half side 0.674 m >= 0.611 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.637 m past it), where a bar at its start yaw (along x, 0.973 m long) overlaps the walls of the 0.738 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 145836 nodes expanded)
name: piano_test3_036
bounds: [-0.824, -2.738, 2.957, 0.824]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.507, -0.000]
object: {name: bar, shape: {box: [0.973, 0.149, 0.100]}, start: [1.631, -0.274], mass: 0.3}
goal: {center: [-0.000, -1.461], size: [0.718, 0.300]}
obstacles:
  - {shape: {box: [2.233, 0.100, 0.300]}, pose: [1.791, 0.419]}
  - {shape: {box: [2.233, 0.100, 0.300]}, pose: [1.791, -0.419]}
  - {shape: {box: [0.100, 0.738, 0.300]}, pose: [2.857, -0.000]}
  - {shape: {box: [0.100, 0.405, 0.300]}, pose: [0.724, 0.572]}
  - {shape: {box: [0.100, 0.405, 0.300]}, pose: [0.724, -0.572]}
  - {shape: {box: [1.548, 0.100, 0.300]}, pose: [-0.000, 0.724]}
  - {shape: {box: [0.100, 1.548, 0.300]}, pose: [-0.724, -0.000]}
  - {shape: {box: [0.405, 0.100, 0.300]}, pose: [0.572, -0.724]}
  - {shape: {box: [0.405, 0.100, 0.300]}, pose: [-0.572, -0.724]}
  - {shape: {box: [0.100, 1.914, 0.300]}, pose: [0.419, -1.631]}
  - {shape: {box: [0.100, 1.914, 0.300]}, pose: [-0.419, -1.631]}
  - {shape: {box: [0.938, 0.100, 0.300]}, pose: [-0.000, -2.638]}
