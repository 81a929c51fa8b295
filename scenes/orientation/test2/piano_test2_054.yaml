# piano_test2_054: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000060: agent_radius=0.110 kind=room bar=1.148x0.169 aspect=6.793 corridor=0.483 room=1.480
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.074 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.094 m), carries it into the room (half side 0.740 m >= 0.638 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.724 m past it), where a bar at its start yaw (along x, 1.148 m long) overlaps the walls of the 0.483 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 144294 nodes expanded)
name: piano_test2_054
bounds: [-0.890, -0.890, 3.232, 2.855]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [2.892, 0.000]
object: {name: bar, shape: {box: [1.148, 0.169, 0.100]}, start: [2.038, -0.137], mass: 0.3}
goal: {center: [-0.000, 1.614], size: [0.463, 0.300]}
obstacles:
  - {shape: {box: [2.442, 0.100, 0.300]}, pose: [1.961, -0.292]}
  - {shape: {box: [2.442, 0.100, 0.300]}, pose: [1.961, 0.292]}
  - {shape: {box: [0.100, 0.483, 0.300]}, pose: [3.132, 0.000]}
  - {shape: {box: [0.100, 0.599, 0.300]}, pose: [0.790, -0.541]}
  - {shape: {box: [0.100, 0.599, 0.300]}, pose: [0.790, 0.541]}
  - {shape: {box: [1.680, 0.100, 0.300]}, pose: [-0.000, -0.790]}
  - {shape: {box: [0.100, 1.680, 0.300]}, pose: [-0.790, 0.000]}
  - {shape: {box: [0.599, 0.100, 0.300]}, pose: [0.541, 0.790]}
  - {shape: {box: [0.599, 0.100, 0.300]}, pose: [-0.541, 0.790]}
  - {shape: {box: [0.100, 1.965, 0.300]}, pose: [0.292, 1.723]}
  - {shape: {box: [0.100, 1.965, 0.300]}, pose: [-0.292, 1.723]}
  - {shape: {box: [0.683, 0.100, 0.300]}, pose: [-0.000, 2.755]}
