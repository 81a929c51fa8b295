# piano_test3_011: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000012: agent_radius=0.110 kind=room bar=0.600x0.134 aspect=4.478 corridor=0.454 room=0.982
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.080 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.100 m), carries it into the room (half side 0.491 m >= 0.387 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.450 m past it), where a bar at its start yaw (along x, 0.600 m long) overlaps the walls of the 0.454 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 84937 nodes expanded)
name: piano_test3_011
bounds: [-0.641, -1.905, 1.965, 0.641]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.625, -0.000]
object: {name: bar, shape: {box: [0.600, 0.134, 0.100]}, start: [1.045, -0.140], mass: 0.3}
goal: {center: [-0.000, -1.091], size: [0.434, 0.300]}
obstacles:
  - {shape: {box: [1.424, 0.100, 0.300]}, pose: [1.203, 0.277]}
  - {shape: {box: [1.424, 0.100, 0.300]}, pose: [1.203, -0.277]}
  - {shape: {box: [0.100, 0.454, 0.300]}, pose: [1.865, -0.000]}
  - {shape: {box: [0.100, 0.364, 0.300]}, pose: [0.541, 0.409]}
  - {shape: {box: [0.100, 0.364, 0.300]}, pose: [0.541, -0.409]}
  - {shape: {box: [1.182, 0.100, 0.300]}, pose: [-0.000, 0.541]}
  - {shape: {box: [0.100, 1.182, 0.300]}, pose: [-0.541, -0.000]}
  - {shape: {box: [0.364, 0.100, 0.300]}, pose: [0.409, -0.541]}
  - {shape: {box: [0.364, 0.100, 0.300]}, pose: [-0.409, -0.541]}
  - {shape: {box: [0.100, 1.264, 0.300]}, pose: [0.277, -1.123]}
  - {shape: {box: [0.100, 1.264, 0.300]}, pose: [-0.277, -1.123]}
  - {shape: {box: [0.654, 0.100, 0.300]}, pose: [-0.000, -1.805]}
