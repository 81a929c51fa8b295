# piano_test_046: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000052: agent_radius=0.100 kind=room bar=0.689x0.072 aspect=9.569 corridor=0.423 room=0.910
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.131 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.151 m), carries it into the room (half side 0.455 m >= 0.385 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.495 m past it), where a bar at its start yaw (along x, 0.689 m long) overlaps the walls of the 0.423 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 73766 nodes expanded)
name: piano_test_046
bounds: [-0.605, -0.605, 2.474, 2.212]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [2.144, 0.000]
object: {name: bar, shape: {box: [0.689, 0.072, 0.100]}, start: [1.529, -0.156], mass: 0.3}
goal: {center: [-0.000, 1.100], size: [0.403, 0.300]}
obstacles:
  - {shape: {box: [1.969, 0.100, 0.300]}, pose: [1.440, -0.262]}
  - {shape: {box: [1.969, 0.100, 0.300]}, pose: [1.440, 0.262]}
  - {shape: {box: [0.100, 0.423, 0.300]}, pose: [2.374, 0.000]}
  - {shape: {box: [0.100, 0.344, 0.300]}, pose: [0.505, -0.383]}
  - {shape: {box: [0.100, 0.344, 0.300]}, pose: [0.505, 0.383]}
  - {shape: {box: [1.110, 0.100, 0.300]}, pose: [-0.000, -0.505]}
  - {shape: {box: [0.100, 1.110, 0.300]}, pose: [-0.505, 0.000]}
  - {shape: {box: [0.344, 0.100, 0.300]}, pose: [0.383, 0.505]}
  - {shape: {box: [0.344, 0.100, 0.300]}, pose: [-0.383, 0.505]}
  - {shape: {box: [0.100, 1.607, 0.300]}, pose: [0.262, 1.259]}
  - {shape: {box: [0.100, 1.607, 0.300]}, pose: [-0.262, 1.259]}
  - {shape: {box: [0.623, 0.100, 0.300]}, pose: [-0.000, 2.112]}
