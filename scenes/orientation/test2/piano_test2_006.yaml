# piano_test2_006: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000007: agent_radius=0.200 kind=room bar=1.003x0.213 aspect=4.709 corridor=0.751 room=1.436
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.118 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.138 m), carries it into the room (half side 0.718 m >= 0.650 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.652 m past it), where a bar at its start yaw (along x, 1.003 m long) overlaps the walls of the 0.751 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 166486 nodes expanded)
name: piano_test2_006
bounds: [-2.792, -2.479, 0.868, 0.868]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.362, -0.000]
object: {name: bar, shape: {box: [1.003, 0.213, 0.100]}, start: [-1.491, -0.249], mass: 0.3}
goal: {center: [0.000, -1.520], size: [0.731, 0.300]}
obstacles:
  - {shape: {box: [2.024, 0.100, 0.300]}, pose: [-1.730, 0.426]}
  - {shape: {box: [2.024, 0.100, 0.300]}, pose: [-1.730, -0.426]}
  - {shape: {box: [0.100, 0.751, 0.300]}, pose: [-2.692, -0.000]}
  - {shape: {box: [0.100, 0.442, 0.300]}, pose: [-0.768, 0.597]}
  - {shape: {box: [0.100, 0.442, 0.300]}, pose: [-0.768, -0.597]}
  - {shape: {box: [1.636, 0.100, 0.300]}, pose: [0.000, 0.768]}
  - {shape: {box: [0.100, 1.636, 0.300]}, pose: [0.768, -0.000]}
  - {shape: {box: [0.442, 0.100, 0.300]}, pose: [-0.597, -0.768]}
  - {shape: {box: [0.442, 0.100, 0.300]}, pose: [0.597, -0.768]}
  - {shape: {box: [0.100, 1.611, 0.300]}, pose: [-0.426, -1.523]}
  - {shape: {box: [0.100, 1.611, 0.300]}, pose: [0.426, -1.523]}
  - {shape: {box: [0.951, 0.100, 0.300]}, pose: [0.000, -2.379]}
