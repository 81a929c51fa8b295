# piano_test2_041: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000046: agent_radius=0.180 kind=room bar=0.760x0.128 aspect=5.938 corridor=0.601 room=1.170
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.093 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.113 m), carries it into the room (half side 0.585 m >= 0.489 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.530 m past it), where a bar at its start yaw (along x, 0.760 m long) overlaps the walls of the 0.601 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 119967 nodes expanded)
name: piano_test2_041
bounds: [-0.735, -2.336, 2.708, 0.735]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.298, -0.000]
object: {name: bar, shape: {box: [0.760, 0.128, 0.100]}, start: [1.568, -0.217], mass: 0.3}
goal: {center: [-0.000, -1.265], size: [0.581, 0.300]}
obstacles:
  - {shape: {box: [2.073, 0.100, 0.300]}, pose: [1.622, 0.351]}
  - {shape: {box: [2.073, 0.100, 0.300]}, pose: [1.622, -0.351]}
  - {shape: {box: [0.100, 0.601, 0.300]}, pose: [2.608, -0.000]}
  - {shape: {box: [0.100, 0.384, 0.300]}, pose: [0.635, 0.493]}
  - {shape: {box: [0.100, 0.384, 0.300]}, pose: [0.635, -0.493]}
  - {shape: {box: [1.370, 0.100, 0.300]}, pose: [-0.000, 0.635]}
  - {shape: {box: [0.100, 1.370, 0.300]}, pose: [-0.635, -0.000]}
  - {shape: {box: [0.384, 0.100, 0.300]}, pose: [0.493, -0.635]}
  - {shape: {box: [0.384, 0.100, 0.300]}, pose: [-0.493, -0.635]}
  - {shape: {box: [0.100, 1.601, 0.300]}, pose: [0.351, -1.386]}
  - {shape: {box: [0.100, 1.601, 0.300]}, pose: [-0.351, -1.386]}
  - {shape: {box: [0.801, 0.100, 0.300]}, pose: [-0.000, -2.236]}
