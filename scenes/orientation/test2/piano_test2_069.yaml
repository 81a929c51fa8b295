# piano_test2_069: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000077: agent_radius=0.140 kind=room bar=0.627x0.066 aspect=9.500 corridor=0.479 room=0.930
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.113 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.133 m), carries it into the room (half side 0.465 m >= 0.375 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.464 m past it), where a bar at its start yaw (along x, 0.627 m long) overlaps the walls of the 0.479 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 74422 nodes expanded)
name: piano_test2_069
bounds: [-2.200, -0.615, 0.615, 1.881]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.830, 0.000]
object: {name: bar, shape: {box: [0.627, 0.066, 0.100]}, start: [-1.206, 0.187], mass: 0.3}
goal: {center: [0.000, 1.079], size: [0.459, 0.300]}
obstacles:
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.307, -0.290]}
  - {shape: {box: [1.685, 0.100, 0.300]}, pose: [-1.307, 0.290]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [-2.100, 0.000]}
  - {shape: {box: [0.100, 0.326, 0.300]}, pose: [-0.515, -0.402]}
  - {shape: {box: [0.100, 0.326, 0.300]}, pose: [-0.515, 0.402]}
  - {shape: {box: [1.130, 0.100, 0.300]}, pose: [0.000, -0.515]}
  - {shape: {box: [0.100, 1.130, 0.300]}, pose: [0.515, 0.000]}
  - {shape: {box: [0.326, 0.100, 0.300]}, pose: [-0.402, 0.515]}
  - {shape: {box: [0.326, 0.100, 0.300]}, pose: [0.402, 0.515]}
  - {shape: {box: [0.100, 1.266, 0.300]}, pose: [-0.290, 1.098]}
  - {shape: {box: [0.100, 1.266, 0.300]}, pose: [0.290, 1.098]}
  - {shape: {box: [0.679, 0.100, 0.300]}, pose: [0.000, 1.781]}
