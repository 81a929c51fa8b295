# piano_test3_069: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000076: agent_radius=0.120 kind=room bar=0.844x0.128 aspect=6.594 corridor=0.494 room=1.224
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.106 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.126 m), carries it into the room (half side 0.612 m >= 0.489 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.572 m past it), where a bar at its start yaw (along x, 0.844 m long) overlaps the walls of the 0.494 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 133129 nodes expanded)
name: piano_test3_069
bounds: [-0.762, -0.762, 2.445, 2.532]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [2.095, 0.000]
object: {name: bar, shape: {box: [0.844, 0.128, 0.100]}, start: [1.383, 0.163], mass: 0.3}
goal: {center: [-0.000, 1.334], size: [0.474, 0.300]}
obstacles:
  - {shape: {box: [1.783, 0.100, 0.300]}, pose: [1.504, -0.297]}
  - {shape: {box: [1.783, 0.100, 0.300]}, pose: [1.504, 0.297]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [2.345, 0.000]}
  - {shape: {box: [0.100, 0.465, 0.300]}, pose: [0.662, -0.480]}
  - {shape: {box: [0.100, 0.465, 0.300]}, pose: [0.662, 0.480]}
  - {shape: {box: [1.424, 0.100, 0.300]}, pose: [-0.000, -0.662]}
  - {shape: {box: [0.100, 1.424, 0.300]}, pose: [-0.662, 0.000]}
  - {shape: {box: [0.465, 0.100, 0.300]}, pose: [0.480, 0.662]}
  - {shape: {box: [0.465, 0.100, 0.300]}, pose: [-0.480, 0.662]}
  - {shape: {box: [0.100, 1.770, 0.300]}, pose: [0.297, 1.497]}
  - {shape: {box: [0.100, 1.770, 0.300]}, pose: [-0.297, 1.497]}
  - {shape: {box: [0.694, 0.100, 0.300]}, pose: [-0.000, 2.432]}
