# piano_test_006: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000007: agent_radius=0.170 kind=room bar=1.095x0.135 aspect=8.111 corridor=0.612 room=1.428
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.117 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.137 m), carries it into the room (half side 0.714 m >= 0.627 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.698 m past it), where a bar at its start yaw (along x, 1.095 m long) overlaps the walls of the 0.612 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 157876 nodes expanded)
name: piano_test_006
bounds: [-2.865, -0.864, 0.864, 2.710]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.465, 0.000]
object: {name: bar, shape: {box: [1.095, 0.135, 0.100]}, start: [-1.578, 0.219], mass: 0.3}
goal: {center: [0.000, 1.562], size: [0.592, 0.300]}
obstacles:
  - {shape: {box: [2.101, 0.100, 0.300]}, pose: [-1.765, -0.356]}
  - {shape: {box: [2.101, 0.100, 0.300]}, pose: [-1.765, 0.356]}
  - {shape: {box: [0.100, 0.612, 0.300]}, pose: [-2.765, 0.000]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [-0.764, -0.560]}
  - {shape: {box: [0.100, 0.508, 0.300]}, pose: [-0.764, 0.560]}
  - {shape: {box: [1.628, 0.100, 0.300]}, pose: [0.000, -0.764]}
  - {shape: {box: [0.100, 1.628, 0.300]}, pose: [0.764, 0.000]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [-0.560, 0.764]}
  - {shape: {box: [0.508, 0.100, 0.300]}, pose: [0.560, 0.764]}
  - {shape: {box: [0.100, 1.846, 0.300]}, pose: [-0.356, 1.637]}
  - {shape: {box: [0.100, 1.846, 0.300]}, pose: [0.356, 1.637]}
  - {shape: {box: [0.812, 0.100, 0.300]}, pose: [0.000, 2.610]}
