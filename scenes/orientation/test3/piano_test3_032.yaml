# piano_test3_032: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000035: agent_radius=0.210 kind=room bar=0.853x0.143 aspect=5.965 corridor=0.684 room=1.228
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.101 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.121 m), carries it into the room (half side 0.614 m >= 0.554 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.577 m past it), where a bar at its start yaw (along x, 0.853 m long) overlaps the walls of the 0.684 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 122336 nodes expanded)
name: piano_test3_032
bounds: [-0.764, -2.579, 2.874, 0.764]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.434, -0.000]
object: {name: bar, shape: {box: [0.853, 0.143, 0.100]}, start: [1.628, -0.251], mass: 0.3}
goal: {center: [-0.000, -1.341], size: [0.664, 0.300]}
obstacles:
  - {shape: {box: [2.210, 0.100, 0.300]}, pose: [1.719, 0.392]}
  - {shape: {box: [2.210, 0.100, 0.300]}, pose: [1.719, -0.392]}
  - {shape: {box: [0.100, 0.684, 0.300]}, pose: [2.774, -0.000]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.664, 0.528]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.664, -0.528]}
  - {shape: {box: [1.428, 0.100, 0.300]}, pose: [-0.000, 0.664]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [-0.664, -0.000]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [0.528, -0.664]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [-0.528, -0.664]}
  - {shape: {box: [0.100, 1.815, 0.300]}, pose: [0.392, -1.521]}
  - {shape: {box: [0.100, 1.815, 0.300]}, pose: [-0.392, -1.521]}
  - {shape: {box: [0.884, 0.100, 0.300]}, pose: [-0.000, -2.479]}
