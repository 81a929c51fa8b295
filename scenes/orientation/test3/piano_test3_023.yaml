# piano_test3_023: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000026: agent_radius=0.230 kind=room bar=1.195x0.123 aspect=9.715 corridor=0.665 room=1.614
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.062 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.082 m), carries it into the room (half side 0.807 m >= 0.694 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.748 m past it), where a bar at its start yaw (along x, 1.195 m long) overlaps the walls of the 0.665 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 205632 nodes expanded)
name: piano_test3_023
bounds: [-3.363, -0.957, 0.957, 2.958]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-2.903, 0.000]
object: {name: bar, shape: {box: [1.195, 0.123, 0.100]}, start: [-1.906, 0.251], mass: 0.3}
goal: {center: [0.000, 1.705], size: [0.645, 0.300]}
obstacles:
  - {shape: {box: [2.506, 0.100, 0.300]}, pose: [-2.060, -0.383]}
  - {shape: {box: [2.506, 0.100, 0.300]}, pose: [-2.060, 0.383]}
  - {shape: {box: [0.100, 0.665, 0.300]}, pose: [-3.263, 0.000]}
  - {shape: {box: [0.100, 0.575, 0.300]}, pose: [-0.857, -0.620]}
  - {shape: {box: [0.100, 0.575, 0.300]}, pose: [-0.857, 0.620]}
  - {shape: {box: [1.814, 0.100, 0.300]}, pose: [0.000, -0.857]}
  - {shape: {box: [0.100, 1.814, 0.300]}, pose: [0.857, 0.000]}
  - {shape: {box: [0.575, 0.100, 0.300]}, pose: [-0.620, 0.857]}
  - {shape: {box: [0.575, 0.100, 0.300]}, pose: [0.620, 0.857]}
  - {shape: {box: [0.100, 2.001, 0.300]}, pose: [-0.383, 1.807]}
  - {shape: {box: [0.100, 2.001, 0.300]}, pose: [0.383, 1.807]}
  - {shape: {box: [0.865, 0.100, 0.300]}, pose: [0.000, 2.858]}
