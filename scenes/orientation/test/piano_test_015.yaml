# piano_test_015: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000018: agent_radius=0.240 kind=room bar=0.866x0.107 aspect=8.093 corridor=0.722 room=1.340
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.115 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.135 m), carries it into the room (half side 0.670 m >= 0.555 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.583 m past it), where a bar at its start yaw (along x, 0.866 m long) overlaps the walls of the 0.722 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 166718 nodes expanded)
name: piano_test_015
bounds: [-2.748, -0.820, 0.820, 2.424]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-2.278, 0.000]
object: {name: bar, shape: {box: [0.866, 0.107, 0.100]}, start: [-1.435, 0.288], mass: 0.3}
goal: {center: [0.000, 1.403], size: [0.702, 0.300]}
obstacles:
  - {shape: {box: [2.028, 0.100, 0.300]}, pose: [-1.684, -0.411]}
  - {shape: {box: [2.028, 0.100, 0.300]}, pose: [-1.684, 0.411]}
  - {shape: {box: [0.100, 0.722, 0.300]}, pose: [-2.648, 0.000]}
  - {shape: {box: [0.100, 0.409, 0.300]}, pose: [-0.720, -0.566]}
  - {shape: {box: [0.100, 0.409, 0.300]}, pose: [-0.720, 0.566]}
  - {shape: {box: [1.540, 0.100, 0.300]}, pose: [0.000, -0.720]}
  - {shape: {box: [0.100, 1.540, 0.300]}, pose: [0.720, 0.000]}
  - {shape: {box: [0.409, 0.100, 0.300]}, pose: [-0.566, 0.720]}
  - {shape: {box: [0.409, 0.100, 0.300]}, pose: [0.566, 0.720]}
  - {shape: {box: [0.100, 1.604, 0.300]}, pose: [-0.411, 1.472]}
  - {shape: {box: [0.100, 1.604, 0.300]}, pose: [0.411, 1.472]}
  - {shape: {box: [0.922, 0.100, 0.300]}, pose: [0.000, 2.324]}
