# piano_test2_059: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000066: agent_radius=0.160 kind=room bar=0.946x0.197 aspect=4.802 corridor=0.660 room=1.326
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.123 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.143 m), carries it into the room (half side 0.663 m >= 0.593 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.623 m past it), where a bar at its start yaw (along x, 0.946 m long) overlaps the walls of the 0.660 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 144828 nodes expanded)
name: piano_test2_059
bounds: [-0.813, -2.475, 2.616, 0.813]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [2.226, -0.000]
object: {name: bar, shape: {box: [0.946, 0.197, 0.100]}, start: [1.423, 0.212], mass: 0.3}
goal: {center: [-0.000, -1.436], size: [0.640, 0.300]}
obstacles:
  - {shape: {box: [1.903, 0.100, 0.300]}, pose: [1.615, 0.380]}
  - {shape: {box: [1.903, 0.100, 0.300]}, pose: [1.615, -0.380]}
  - {shape: {box: [0.100, 0.660, 0.300]}, pose: [2.516, -0.000]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.713, 0.547]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [0.713, -0.547]}
  - {shape: {box: [1.526, 0.100, 0.300]}, pose: [-0.000, 0.713]}
  - {shape: {box: [0.100, 1.526, 0.300]}, pose: [-0.713, -0.000]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [0.547, -0.713]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [-0.547, -0.713]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [0.380, -1.494]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [-0.380, -1.494]}
  - {shape: {box: [0.860, 0.100, 0.300]}, pose: [-0.000, -2.375]}
