# piano_test2_043: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000048: agent_radius=0.140 kind=room bar=0.905x0.122 aspect=7.418 corridor=0.498 room=1.230
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.076 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.096 m), carries it into the room (half side 0.615 m >= 0.523 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.603 m past it), where a bar at its start yaw (along x, 0.905 m long) overlaps the walls of the 0.498 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 119858 nodes expanded)
name: piano_test2_043
bounds: [-2.565, -2.307, 0.765, 0.765]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-2.195, -0.000]
object: {name: bar, shape: {box: [0.905, 0.122, 0.100]}, start: [-1.432, 0.168], mass: 0.3}
goal: {center: [0.000, -1.368], size: [0.478, 0.300]}
obstacles:
  - {shape: {box: [1.900, 0.100, 0.300]}, pose: [-1.565, 0.299]}
  - {shape: {box: [1.900, 0.100, 0.300]}, pose: [-1.565, -0.299]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [-2.465, -0.000]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [-0.665, 0.482]}
  - {shape: {box: [0.100, 0.466, 0.300]}, pose: [-0.665, -0.482]}
  - {shape: {box: [1.430, 0.100, 0.300]}, pose: [0.000, 0.665]}
  - {shape: {box: [0.100, 1.430, 0.300]}, pose: [0.665, -0.000]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [-0.482, -0.665]}
  - {shape: {box: [0.466, 0.100, 0.300]}, pose: [0.482, -0.665]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [-0.299, -1.386]}
  - {shape: {box: [0.100, 1.542, 0.300]}, pose: [0.299, -1.386]}
  - {shape: {box: [0.698, 0.100, 0.300]}, pose: [0.000, -2.207]}
