# piano_test3_014: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000015: agent_radius=0.210 kind=room bar=0.949x0.112 aspect=8.473 corridor=0.631 room=1.340
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.079 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.099 m), carries it into the room (half side 0.670 m >= 0.573 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.625 m past it), where a bar at its start yaw (along x, 0.949 m long) overlaps the walls of the 0.631 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 150171 nodes expanded)
name: piano_test3_014
bounds: [-0.820, -2.517, 2.914, 0.820]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.474, -0.000]
object: {name: bar, shape: {box: [0.949, 0.112, 0.100]}, start: [1.620, -0.240], mass: 0.3}
goal: {center: [-0.000, -1.445], size: [0.611, 0.300]}
obstacles:
  - {shape: {box: [2.194, 0.100, 0.300]}, pose: [1.767, 0.366]}
  - {shape: {box: [2.194, 0.100, 0.300]}, pose: [1.767, -0.366]}
  - {shape: {box: [0.100, 0.631, 0.300]}, pose: [2.814, -0.000]}
  - {shape: {box: [0.100, 0.455, 0.300]}, pose: [0.720, 0.543]}
  - {shape: {box: [0.100, 0.455, 0.300]}, pose: [0.720, -0.543]}
  - {shape: {box: [1.540, 0.100, 0.300]}, pose: [-0.000, 0.720]}
  - {shape: {box: [0.100, 1.540, 0.300]}, pose: [-0.720, -0.000]}
  - {shape: {box: [0.455, 0.100, 0.300]}, pose: [0.543, -0.720]}
  - {shape: {box: [0.455, 0.100, 0.300]}, pose: [-0.543, -0.720]}
  - {shape: {box: [0.100, 1.697, 0.300]}, pose: [0.366, -1.519]}
  - {shape: {box: [0.100, 1.697, 0.300]}, pose: [-0.366, -1.519]}
  - {shape: {box: [0.831, 0.100, 0.300]}, pose: [-0.000, -2.417]}
