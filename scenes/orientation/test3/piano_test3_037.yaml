# piano_test3_037: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000040: agent_radius=0.250 kind=room bar=1.066x0.192 aspect=5.552 corridor=0.813 room=1.502
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.101 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.121 m), carries it into the room (half side 0.751 m >= 0.692 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.683 m past it), where a bar at its start yaw (along x, 1.066 m long) overlaps the walls of the 0.813 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 180538 nodes expanded)
name: piano_test3_037
bounds: [-3.168, -0.901, 0.901, 2.793]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-2.688, 0.000]
object: {name: bar, shape: {box: [1.066, 0.192, 0.100]}, start: [-1.735, -0.291], mass: 0.3}
goal: {center: [0.000, 1.584], size: [0.793, 0.300]}
obstacles:
  - {shape: {box: [2.367, 0.100, 0.300]}, pose: [-1.935, -0.456]}
  - {shape: {box: [2.367, 0.100, 0.300]}, pose: [-1.935, 0.456]}
  - {shape: {box: [0.100, 0.813, 0.300]}, pose: [-3.068, 0.000]}
  - {shape: {box: [0.100, 0.445, 0.300]}, pose: [-0.801, -0.629]}
  - {shape: {box: [0.100, 0.445, 0.300]}, pose: [-0.801, 0.629]}
  - {shape: {box: [1.702, 0.100, 0.300]}, pose: [0.000, -0.801]}
  - {shape: {box: [0.100, 1.702, 0.300]}, pose: [0.801, 0.000]}
  - {shape: {box: [0.445, 0.100, 0.300]}, pose: [-0.629, 0.801]}
  - {shape: {box: [0.445, 0.100, 0.300]}, pose: [0.629, 0.801]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [-0.456, 1.697]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [0.456, 1.697]}
  - {shape: {box: [1.013, 0.100, 0.300]}, pose: [0.000, 2.693]}
