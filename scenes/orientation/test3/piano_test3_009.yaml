# piano_test3_009: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000010: agent_radius=0.200 kind=room bar=0.929x0.191 aspect=4.864 corridor=0.737 room=1.506
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.126 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.146 m), carries it into the room (half side 0.753 m >= 0.607 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.615 m past it), where a bar at its start yaw (along x, 0.929 m long) overlaps the walls of the 0.737 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 233827 nodes expanded)
name: piano_test3_009
bounds: [-3.005, -0.903, 0.903, 2.698]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.575, 0.000]
object: {name: bar, shape: {box: [0.929, 0.191, 0.100]}, start: [-1.741, -0.253], mass: 0.3}
goal: {center: [0.000, 1.518], size: [0.717, 0.300]}
obstacles:
  - {shape: {box: [2.202, 0.100, 0.300]}, pose: [-1.854, -0.419]}
  - {shape: {box: [2.202, 0.100, 0.300]}, pose: [-1.854, 0.419]}
  - {shape: {box: [0.100, 0.737, 0.300]}, pose: [-2.905, 0.000]}
  - {shape: {box: [0.100, 0.485, 0.300]}, pose: [-0.803, -0.611]}
  - {shape: {box: [0.100, 0.485, 0.300]}, pose: [-0.803, 0.611]}
  - {shape: {box: [1.706, 0.100, 0.300]}, pose: [0.000, -0.803]}
  - {shape: {box: [0.100, 1.706, 0.300]}, pose: [0.803, 0.000]}
  - {shape: {box: [0.485, 0.100, 0.300]}, pose: [-0.611, 0.803]}
  - {shape: {box: [0.485, 0.100, 0.300]}, pose: [0.611, 0.803]}
  - {shape: {box: [0.100, 1.795, 0.300]}, pose: [-0.419, 1.651]}
  - {shape: {box: [0.100, 1.795, 0.300]}, pose: [0.419, 1.651]}
  - {shape: {box: [0.937, 0.100, 0.300]}, pose: [0.000, 2.598]}
