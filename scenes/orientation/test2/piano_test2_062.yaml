# piano_test2_062: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000069: agent_radius=0.140 kind=room bar=0.671x0.127 aspect=5.283 corridor=0.505 room=1.128
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.078 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.098 m), carries it into the room (half side 0.564 m >= 0.429 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.486 m past it), where a bar at its start yaw (along x, 0.671 m long) overlaps the walls of the 0.505 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 125125 nodes expanded)
name: piano_test2_062
bounds: [-2.271, -2.079, 0.714, 0.714]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.901, -0.000]
object: {name: bar, shape: {box: [0.671, 0.127, 0.100]}, start: [-1.256, -0.169], mass: 0.3}
goal: {center: [0.000, -1.200], size: [0.485, 0.300]}
obstacles:
  - {shape: {box: [1.657, 0.100, 0.300]}, pose: [-1.393, 0.303]}
  - {shape: {box: [1.657, 0.100, 0.300]}, pose: [-1.393, -0.303]}
  - {shape: {box: [0.100, 0.505, 0.300]}, pose: [-2.171, -0.000]}
  - {shape: {box: [0.100, 0.411, 0.300]}, pose: [-0.614, 0.458]}
  - {shape: {box: [0.100, 0.411, 0.300]}, pose: [-0.614, -0.458]}
  - {shape: {box: [1.328, 0.100, 0.300]}, pose: [0.000, 0.614]}
  - {shape: {box: [0.100, 1.328, 0.300]}, pose: [0.614, -0.000]}
  - {shape: {box: [0.411, 0.100, 0.300]}, pose: [-0.458, -0.614]}
  - {shape: {box: [0.411, 0.100, 0.300]}, pose: [0.458, -0.614]}
  - {shape: {box: [0.100, 1.365, 0.300]}, pose: [-0.303, -1.247]}
  - {shape: {box: [0.100, 1.365, 0.300]}, pose: [0.303, -1.247]}
  - {shape: {box: [0.705, 0.100, 0.300]}, pose: [0.000, -1.979]}
