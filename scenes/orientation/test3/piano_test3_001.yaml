# piano_test3_001: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000001: agent_radius=0.210 kind=room bar=0.792x0.145 aspect=5.462 corridor=0.677 room=1.186
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.092 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.112 m), carries it into the room (half side 0.593 m >= 0.532 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.546 m past it), where a bar at its start yaw (along x, 0.792 m long) overlaps the walls of the 0.677 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 113379 nodes expanded)
name: piano_test3_001
bounds: [-0.743, -0.743, 2.468, 2.456]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.028, 0.000]
object: {name: bar, shape: {box: [0.792, 0.145, 0.100]}, start: [1.252, 0.246], mass: 0.3}
goal: {center: [-0.000, 1.289], size: [0.657, 0.300]}
obstacles:
  - {shape: {box: [1.825, 0.100, 0.300]}, pose: [1.506, -0.389]}
  - {shape: {box: [1.825, 0.100, 0.300]}, pose: [1.506, 0.389]}
  - {shape: {box: [0.100, 0.677, 0.300]}, pose: [2.368, 0.000]}
  - {shape: {box: [0.100, 0.354, 0.300]}, pose: [0.643, -0.516]}
  - {shape: {box: [0.100, 0.354, 0.300]}, pose: [0.643, 0.516]}
  - {shape: {box: [1.386, 0.100, 0.300]}, pose: [-0.000, -0.643]}
  - {shape: {box: [0.100, 1.386, 0.300]}, pose: [-0.643, 0.000]}
  - {shape: {box: [0.354, 0.100, 0.300]}, pose: [0.516, 0.643]}
  - {shape: {box: [0.354, 0.100, 0.300]}, pose: [-0.516, 0.643]}
  - {shape: {box: [0.100, 1.713, 0.300]}, pose: [0.389, 1.450]}
  - {shape: {box: [0.100, 1.713, 0.300]}, pose: [-0.389, 1.450]}
  - {shape: {box: [0.877, 0.100, 0.300]}, pose: [-0.000, 2.356]}
