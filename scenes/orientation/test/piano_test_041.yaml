# piano_test_041: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000047: agent_radius=0.120 kind=room bar=0.671x0.069 aspect=9.725 corridor=0.456 room=1.006
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.127 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.147 m), carries it into the room (half side 0.503 m >= 0.385 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.486 m past it), where a bar at its start yaw (along x, 0.671 m long) overlaps the walls of the 0.456 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 93213 nodes expanded)
name: piano_test_041
bounds: [-2.409, -2.021, 0.653, 0.653]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-2.059, -0.000]
object: {name: bar, shape: {box: [0.671, 0.069, 0.100]}, start: [-1.434, -0.174], mass: 0.3}
goal: {center: [0.000, -1.139], size: [0.436, 0.300]}
obstacles:
  - {shape: {box: [1.856, 0.100, 0.300]}, pose: [-1.431, 0.278]}
  - {shape: {box: [1.856, 0.100, 0.300]}, pose: [-1.431, -0.278]}
  - {shape: {box: [0.100, 0.456, 0.300]}, pose: [-2.309, -0.000]}
  - {shape: {box: [0.100, 0.375, 0.300]}, pose: [-0.553, 0.416]}
  - {shape: {box: [0.100, 0.375, 0.300]}, pose: [-0.553, -0.416]}
  - {shape: {box: [1.206, 0.100, 0.300]}, pose: [0.000, 0.553]}
  - {shape: {box: [0.100, 1.206, 0.300]}, pose: [0.553, -0.000]}
  - {shape: {box: [0.375, 0.100, 0.300]}, pose: [-0.416, -0.553]}
  - {shape: {box: [0.375, 0.100, 0.300]}, pose: [0.416, -0.553]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [-0.278, -1.187]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [0.278, -1.187]}
  - {shape: {box: [0.656, 0.100, 0.300]}, pose: [0.000, -1.921]}
