# piano_dev_008: orientation dev problem of `regrasp scenes --family piano --set dev`.
# piano seed 10: agent_radius=0.180 kind=room bar=0.831x0.147 aspect=5.653 corridor=0.648 room=1.226
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.121 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.141 m), carries it into the room (half side 0.613 m >= 0.529 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.566 m past it), where a bar at its start yaw (along x, 0.831 m long) overlaps the walls of the 0.648 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 139554 nodes expanded)
name: piano_dev_008
bounds: [-0.763, -2.509, 2.617, 0.763]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.207, -0.000]
object: {name: bar, shape: {box: [0.831, 0.147, 0.100]}, start: [1.442, 0.231], mass: 0.3}
goal: {center: [-0.000, -1.329], size: [0.628, 0.300]}
obstacles:
  - {shape: {box: [1.954, 0.100, 0.300]}, pose: [1.590, 0.374]}
  - {shape: {box: [1.954, 0.100, 0.300]}, pose: [1.590, -0.374]}
  - {shape: {box: [0.100, 0.648, 0.300]}, pose: [2.517, -0.000]}
  - {shape: {box: [0.100, 0.389, 0.300]}, pose: [0.663, 0.519]}
  - {shape: {box: [0.100, 0.389, 0.300]}, pose: [0.663, -0.519]}
  - {shape: {box: [1.426, 0.100, 0.300]}, pose: [-0.000, 0.663]}
  - {shape: {box: [0.100, 1.426, 0.300]}, pose: [-0.663, -0.000]}
  - {shape: {box: [0.389, 0.100, 0.300]}, pose: [0.519, -0.663]}
  - {shape: {box: [0.389, 0.100, 0.300]}, pose: [-0.519, -0.663]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [0.374, -1.486]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [-0.374, -1.486]}
  - {shape: {box: [0.848, 0.100, 0.300]}, pose: [-0.000, -2.409]}
