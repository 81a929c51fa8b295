# piano_test_053: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000060: agent_radius=0.250 kind=room bar=0.960x0.168 aspect=5.714 corridor=0.766 room=1.398
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.078 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.098 m), carries it into the room (half side 0.699 m >= 0.636 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.630 m past it), where a bar at its start yaw (along x, 0.960 m long) overlaps the walls of the 0.766 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 157432 nodes expanded)
name: piano_test_053
bounds: [-0.849, -2.508, 3.131, 0.849]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [2.651, -0.000]
object: {name: bar, shape: {box: [0.960, 0.168, 0.100]}, start: [1.751, 0.279], mass: 0.3}
goal: {center: [-0.000, -1.479], size: [0.746, 0.300]}
obstacles:
  - {shape: {box: [2.382, 0.100, 0.300]}, pose: [1.890, 0.433]}
  - {shape: {box: [2.382, 0.100, 0.300]}, pose: [1.890, -0.433]}
  - {shape: {box: [0.100, 0.766, 0.300]}, pose: [3.031, -0.000]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.749, 0.591]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.749, -0.591]}
  - {shape: {box: [1.598, 0.100, 0.300]}, pose: [-0.000, 0.749]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [-0.749, -0.000]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [0.591, -0.749]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [-0.591, -0.749]}
  - {shape: {box: [0.100, 1.659, 0.300]}, pose: [0.433, -1.529]}
  - {shape: {box: [0.100, 1.659, 0.300]}, pose: [-0.433, -1.529]}
  - {shape: {box: [0.966, 0.100, 0.300]}, pose: [-0.000, -2.408]}
