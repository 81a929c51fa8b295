# piano_test2_047: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000052: agent_radius=0.220 kind=room bar=0.749x0.104 aspect=7.202 corridor=0.625 room=1.096
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.061 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.081 m), carries it into the room (half side 0.548 m >= 0.495 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.525 m past it), where a bar at its start yaw (along x, 0.749 m long) overlaps the walls of the 0.625 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 93752 nodes expanded)
name: piano_test2_047
bounds: [-0.698, -2.220, 2.645, 0.698]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.195, -0.000]
object: {name: bar, shape: {box: [0.749, 0.104, 0.100]}, start: [1.431, 0.241], mass: 0.3}
goal: {center: [-0.000, -1.223], size: [0.605, 0.300]}
obstacles:
  - {shape: {box: [2.047, 0.100, 0.300]}, pose: [1.572, 0.363]}
  - {shape: {box: [2.047, 0.100, 0.300]}, pose: [1.572, -0.363]}
  - {shape: {box: [0.100, 0.625, 0.300]}, pose: [2.545, -0.000]}
  - {shape: {box: [0.100, 0.336, 0.300]}, pose: [0.598, 0.480]}
  - {shape: {box: [0.100, 0.336, 0.300]}, pose: [0.598, -0.480]}
  - {shape: {box: [1.296, 0.100, 0.300]}, pose: [-0.000, 0.598]}
  - {shape: {box: [0.100, 1.296, 0.300]}, pose: [-0.598, -0.000]}
  - {shape: {box: [0.336, 0.100, 0.300]}, pose: [0.480, -0.598]}
  - {shape: {box: [0.336, 0.100, 0.300]}, pose: [-0.480, -0.598]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [0.363, -1.309]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [-0.363, -1.309]}
  - {shape: {box: [0.825, 0.100, 0.300]}, pose: [-0.000, -2.120]}
