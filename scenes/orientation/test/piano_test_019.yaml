# piano_test_019: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000022: agent_radius=0.180 kind=room bar=1.124x0.170 aspect=6.612 corridor=0.634 room=1.472
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.084 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.104 m), carries it into the room (half side 0.736 m >= 0.662 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.712 m past it), where a bar at its start yaw (along x, 1.124 m long) overlaps the walls of the 0.634 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 155575 nodes expanded)
name: piano_test_019
bounds: [-0.886, -0.886, 3.211, 2.771]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.801, 0.000]
object: {name: bar, shape: {box: [1.124, 0.170, 0.100]}, start: [1.889, 0.212], mass: 0.3}
goal: {center: [-0.000, 1.598], size: [0.614, 0.300]}
obstacles:
  - {shape: {box: [2.425, 0.100, 0.300]}, pose: [1.949, -0.367]}
  - {shape: {box: [2.425, 0.100, 0.300]}, pose: [1.949, 0.367]}
  - {shape: {box: [0.100, 0.634, 0.300]}, pose: [3.111, 0.000]}
  - {shape: {box: [0.100, 0.519, 0.300]}, pose: [0.786, -0.577]}
  - {shape: {box: [0.100, 0.519, 0.300]}, pose: [0.786, 0.577]}
  - {shape: {box: [1.672, 0.100, 0.300]}, pose: [-0.000, -0.786]}
  - {shape: {box: [0.100, 1.672, 0.300]}, pose: [-0.786, 0.000]}
  - {shape: {box: [0.519, 0.100, 0.300]}, pose: [0.577, 0.786]}
  - {shape: {box: [0.519, 0.100, 0.300]}, pose: [-0.577, 0.786]}
  - {shape: {box: [0.100, 1.885, 0.300]}, pose: [0.367, 1.679]}
  - {shape: {box: [0.100, 1.885, 0.300]}, pose: [-0.367, 1.679]}
  - {shape: {box: [0.834, 0.100, 0.300]}, pose: [-0.000, 2.671]}
