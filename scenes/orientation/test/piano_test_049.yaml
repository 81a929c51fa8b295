# piano_test_049: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000055: agent_radius=0.220 kind=room bar=0.787x0.096 aspect=8.198 corridor=0.645 room=1.208
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.089 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.109 m), carries it into the room (half side 0.604 m >= 0.505 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.544 m past it), where a bar at its start yaw (along x, 0.787 m long) overlaps the walls of the 0.645 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 134889 nodes expanded)
name: piano_test_049
bounds: [-0.754, -2.264, 2.757, 0.754]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.307, -0.000]
object: {name: bar, shape: {box: [0.787, 0.096, 0.100]}, start: [1.524, 0.255], mass: 0.3}
goal: {center: [-0.000, -1.298], size: [0.625, 0.300]}
obstacles:
  - {shape: {box: [2.103, 0.100, 0.300]}, pose: [1.656, 0.373]}
  - {shape: {box: [2.103, 0.100, 0.300]}, pose: [1.656, -0.373]}
  - {shape: {box: [0.100, 0.645, 0.300]}, pose: [2.657, -0.000]}
  - {shape: {box: [0.100, 0.381, 0.300]}, pose: [0.654, 0.513]}
  - {shape: {box: [0.100, 0.381, 0.300]}, pose: [0.654, -0.513]}
  - {shape: {box: [1.408, 0.100, 0.300]}, pose: [-0.000, 0.654]}
  - {shape: {box: [0.100, 1.408, 0.300]}, pose: [-0.654, -0.000]}
  - {shape: {box: [0.381, 0.100, 0.300]}, pose: [0.513, -0.654]}
  - {shape: {box: [0.381, 0.100, 0.300]}, pose: [-0.513, -0.654]}
  - {shape: {box: [0.100, 1.510, 0.300]}, pose: [0.373, -1.359]}
  - {shape: {box: [0.100, 1.510, 0.300]}, pose: [-0.373, -1.359]}
  - {shape: {box: [0.845, 0.100, 0.300]}, pose: [-0.000, -2.164]}
