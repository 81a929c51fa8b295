# piano_test_068: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000076: agent_radius=0.230 kind=room bar=1.023x0.116 aspect=8.819 corridor=0.664 room=1.446
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.068 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.088 m), carries it into the room (half side 0.723 m >= 0.618 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.662 m past it), where a bar at its start yaw (along x, 1.023 m long) overlaps the walls of the 0.664 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 173541 nodes expanded)
name: piano_test_068
bounds: [-0.873, -0.873, 3.213, 2.581]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.753, 0.000]
object: {name: bar, shape: {box: [1.023, 0.116, 0.100]}, start: [1.842, 0.254], mass: 0.3}
goal: {center: [-0.000, 1.535], size: [0.644, 0.300]}
obstacles:
  - {shape: {box: [2.440, 0.100, 0.300]}, pose: [1.943, -0.382]}
  - {shape: {box: [2.440, 0.100, 0.300]}, pose: [1.943, 0.382]}
  - {shape: {box: [0.100, 0.664, 0.300]}, pose: [3.113, 0.000]}
  - {shape: {box: [0.100, 0.491, 0.300]}, pose: [0.773, -0.578]}
  - {shape: {box: [0.100, 0.491, 0.300]}, pose: [0.773, 0.578]}
  - {shape: {box: [1.646, 0.100, 0.300]}, pose: [-0.000, -0.773]}
  - {shape: {box: [0.100, 1.646, 0.300]}, pose: [-0.773, 0.000]}
  - {shape: {box: [0.491, 0.100, 0.300]}, pose: [0.578, 0.773]}
  - {shape: {box: [0.491, 0.100, 0.300]}, pose: [-0.578, 0.773]}
  - {shape: {box: [0.100, 1.708, 0.300]}, pose: [0.382, 1.577]}
  - {shape: {box: [0.100, 1.708, 0.300]}, pose: [-0.382, 1.577]}
  - {shape: {box: [0.864, 0.100, 0.300]}, pose: [-0.000, 2.481]}
