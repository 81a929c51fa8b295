# piano_test_044: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000050: agent_radius=0.140 kind=room bar=0.985x0.153 aspect=6.438 corridor=0.548 room=1.378
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.095 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.115 m), carries it into the room (half side 0.689 m >= 0.573 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.643 m past it), where a bar at its start yaw (along x, 0.985 m long) overlaps the walls of the 0.548 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 159725 nodes expanded)
name: piano_test_044
bounds: [-0.839, -2.740, 2.813, 0.839]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [2.443, -0.000]
object: {name: bar, shape: {box: [0.985, 0.153, 0.100]}, start: [1.641, 0.178], mass: 0.3}
goal: {center: [-0.000, -1.482], size: [0.528, 0.300]}
obstacles:
  - {shape: {box: [2.074, 0.100, 0.300]}, pose: [1.726, 0.324]}
  - {shape: {box: [2.074, 0.100, 0.300]}, pose: [1.726, -0.324]}
  - {shape: {box: [0.100, 0.548, 0.300]}, pose: [2.713, -0.000]}
  - {shape: {box: [0.100, 0.515, 0.300]}, pose: [0.739, 0.532]}
  - {shape: {box: [0.100, 0.515, 0.300]}, pose: [0.739, -0.532]}
  - {shape: {box: [1.578, 0.100, 0.300]}, pose: [-0.000, 0.739]}
  - {shape: {box: [0.100, 1.578, 0.300]}, pose: [-0.739, -0.000]}
  - {shape: {box: [0.515, 0.100, 0.300]}, pose: [0.532, -0.739]}
  - {shape: {box: [0.515, 0.100, 0.300]}, pose: [-0.532, -0.739]}
  - {shape: {box: [0.100, 1.901, 0.300]}, pose: [0.324, -1.640]}
  - {shape: {box: [0.100, 1.901, 0.300]}, pose: [-0.324, -1.640]}
  - {shape: {box: [0.748, 0.100, 0.300]}, pose: [-0.000, -2.640]}
