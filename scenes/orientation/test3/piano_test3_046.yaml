# piano_test3_046: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000050: agent_radius=0.200 kind=room bar=0.898x0.134 aspect=6.701 corridor=0.668 room=1.372
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.114 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.134 m), carries it into the room (half side 0.686 m >= 0.560 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.599 m past it), where a bar at its start yaw (along x, 0.898 m long) overlaps the walls of the 0.668 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 185969 nodes expanded)
name: piano_test3_046
bounds: [-2.734, -0.836, 0.836, 2.475]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.304, 0.000]
object: {name: bar, shape: {box: [0.898, 0.134, 0.100]}, start: [-1.485, -0.247], mass: 0.3}
goal: {center: [0.000, 1.435], size: [0.648, 0.300]}
obstacles:
  - {shape: {box: [1.998, 0.100, 0.300]}, pose: [-1.685, -0.384]}
  - {shape: {box: [1.998, 0.100, 0.300]}, pose: [-1.685, 0.384]}
  - {shape: {box: [0.100, 0.668, 0.300]}, pose: [-2.634, 0.000]}
  - {shape: {box: [0.100, 0.452, 0.300]}, pose: [-0.736, -0.560]}
  - {shape: {box: [0.100, 0.452, 0.300]}, pose: [-0.736, 0.560]}
  - {shape: {box: [1.572, 0.100, 0.300]}, pose: [0.000, -0.736]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [0.736, 0.000]}
  - {shape: {box: [0.452, 0.100, 0.300]}, pose: [-0.560, 0.736]}
  - {shape: {box: [0.452, 0.100, 0.300]}, pose: [0.560, 0.736]}
  - {shape: {box: [0.100, 1.639, 0.300]}, pose: [-0.384, 1.506]}
  - {shape: {box: [0.100, 1.639, 0.300]}, pose: [0.384, 1.506]}
  - {shape: {box: [0.868, 0.100, 0.300]}, pose: [0.000, 2.375]}
