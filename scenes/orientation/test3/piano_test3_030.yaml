# piano_test3_030: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000033: agent_radius=0.190 kind=room bar=0.955x0.120 aspect=7.958 corridor=0.651 room=1.398
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.131 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.151 m), carries it into the room (half side 0.699 m >= 0.569 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.628 m past it), where a bar at its start yaw (along x, 0.955 m long) overlaps the walls of the 0.651 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 192847 nodes expanded)
name: piano_test3_030
bounds: [-0.849, -0.849, 2.762, 2.457]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [2.342, 0.000]
object: {name: bar, shape: {box: [0.955, 0.120, 0.100]}, start: [1.505, -0.246], mass: 0.3}
goal: {center: [-0.000, 1.477], size: [0.631, 0.300]}
obstacles:
  - {shape: {box: [2.013, 0.100, 0.300]}, pose: [1.706, -0.376]}
  - {shape: {box: [2.013, 0.100, 0.300]}, pose: [1.706, 0.376]}
  - {shape: {box: [0.100, 0.651, 0.300]}, pose: [2.662, 0.000]}
  - {shape: {box: [0.100, 0.473, 0.300]}, pose: [0.749, -0.562]}
  - {shape: {box: [0.100, 0.473, 0.300]}, pose: [0.749, 0.562]}
  - {shape: {box: [1.598, 0.100, 0.300]}, pose: [-0.000, -0.749]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [-0.749, 0.000]}
  - {shape: {box: [0.473, 0.100, 0.300]}, pose: [0.562, 0.749]}
  - {shape: {box: [0.473, 0.100, 0.300]}, pose: [-0.562, 0.749]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [0.376, 1.503]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [-0.376, 1.503]}
  - {shape: {box: [0.851, 0.100, 0.300]}, pose: [-0.000, 2.357]}
