# piano_test3_034: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000037: agent_radius=0.190 kind=room bar=1.080x0.198 aspect=5.455 corridor=0.670 room=1.472
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.072 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.092 m), carries it into the room (half side 0.736 m >= 0.665 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.690 m past it), where a bar at its start yaw (along x, 1.080 m long) overlaps the walls of the 0.670 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 160479 nodes expanded)
name: piano_test3_034
bounds: [-0.886, -2.742, 3.322, 0.886]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [2.902, -0.000]
object: {name: bar, shape: {box: [1.080, 0.198, 0.100]}, start: [2.002, -0.216], mass: 0.3}
goal: {center: [-0.000, -1.576], size: [0.650, 0.300]}
obstacles:
  - {shape: {box: [2.536, 0.100, 0.300]}, pose: [2.004, 0.385]}
  - {shape: {box: [2.536, 0.100, 0.300]}, pose: [2.004, -0.385]}
  - {shape: {box: [0.100, 0.670, 0.300]}, pose: [3.222, -0.000]}
  - {shape: {box: [0.100, 0.501, 0.300]}, pose: [0.786, 0.586]}
  - {shape: {box: [0.100, 0.501, 0.300]}, pose: [0.786, -0.586]}
  - {shape: {box: [1.672, 0.100, 0.300]}, pose: [-0.000, 0.786]}
  - {shape: {box: [0.100, 1.672, 0.300]}, pose: [-0.786, -0.000]}
  - {shape: {box: [0.501, 0.100, 0.300]}, pose: [0.586, -0.786]}
  - {shape: {box: [0.501, 0.100, 0.300]}, pose: [-0.586, -0.786]}
  - {shape: {box: [0.100, 1.856, 0.300]}, pose: [0.385, -1.664]}
  - {shape: {box: [0.100, 1.856, 0.300]}, pose: [-0.385, -1.664]}
  - {shape: {box: [0.870, 0.100, 0.300]}, pose: [-0.000, -2.642]}
