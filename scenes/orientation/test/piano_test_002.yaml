# piano_test_002: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000002: agent_radius=0.150 kind=room bar=0.659x0.070 aspect=9.414 corridor=0.483 room=1.036
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.093 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.113 m), carries it into the room (half side 0.518 m >= 0.396 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.480 m past it), where a bar at its start yaw (along x, 0.659 m long) overlaps the walls of the 0.483 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 104196 nodes expanded)
name: piano_test_002
bounds: [-2.332, -0.668, 0.668, 2.239]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-1.952, 0.000]
object: {name: bar, shape: {box: [0.659, 0.070, 0.100]}, start: [-1.302, 0.187], mass: 0.3}
goal: {center: [0.000, 1.148], size: [0.463, 0.300]}
obstacles:
  - {shape: {box: [1.764, 0.100, 0.300]}, pose: [-1.400, -0.292]}
  - {shape: {box: [1.764, 0.100, 0.300]}, pose: [-1.400, 0.292]}
  - {shape: {box: [0.100, 0.483, 0.300]}, pose: [-2.232, 0.000]}
  - {shape: {box: [0.100, 0.377, 0.300]}, pose: [-0.568, -0.430]}
  - {shape: {box: [0.100, 0.377, 0.300]}, pose: [-0.568, 0.430]}
  - {shape: {box: [1.236, 0.100, 0.300]}, pose: [0.000, -0.568]}
  - {shape: {box: [0.100, 1.236, 0.300]}, pose: [0.568, 0.000]}
  - {shape: {box: [0.377, 0.100, 0.300]}, pose: [-0.430, 0.568]}
  - {shape: {box: [0.377, 0.100, 0.300]}, pose: [0.430, 0.568]}
  - {shape: {box: [0.100, 1.571, 0.300]}, pose: [-0.292, 1.304]}
  - {shape: {box: [0.100, 1.571, 0.300]}, pose: [0.292, 1.304]}
  - {shape: {box: [0.683, 0.100, 0.300]}, pose: [0.000, 2.139]}
