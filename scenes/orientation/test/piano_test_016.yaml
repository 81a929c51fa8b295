# piano_test_016: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000019: agent_radius=0.200 kind=room bar=1.074x0.179 aspect=6.000 corridor=0.696 room=1.480
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.097 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.117 m), carries it into the room (half side 0.740 m >= 0.657 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.687 m past it), where a bar at its start yaw (along x, 1.074 m long) overlaps the walls of the 0.696 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 172439 nodes expanded)
name: piano_test_016
bounds: [-0.890, -2.924, 3.171, 0.890]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [2.741, -0.000]
object: {name: bar, shape: {box: [1.074, 0.179, 0.100]}, start: [1.834, -0.238], mass: 0.3}
goal: {center: [-0.000, -1.577], size: [0.676, 0.300]}
obstacles:
  - {shape: {box: [2.381, 0.100, 0.300]}, pose: [1.930, 0.398]}
  - {shape: {box: [2.381, 0.100, 0.300]}, pose: [1.930, -0.398]}
  - {shape: {box: [0.100, 0.696, 0.300]}, pose: [3.071, -0.000]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.790, 0.594]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.790, -0.594]}
  - {shape: {box: [1.680, 0.100, 0.300]}, pose: [-0.000, 0.790]}
  - {shape: {box: [0.100, 1.680, 0.300]}, pose: [-0.790, -0.000]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [0.594, -0.790]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [-0.594, -0.790]}
  - {shape: {box: [0.100, 2.034, 0.300]}, pose: [0.398, -1.757]}
  - {shape: {box: [0.100, 2.034, 0.300]}, pose: [-0.398, -1.757]}
  - {shape: {box: [0.896, 0.100, 0.300]}, pose: [-0.000, -2.824]}
