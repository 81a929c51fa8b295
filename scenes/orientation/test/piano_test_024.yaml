# piano_test_024: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000028: agent_radius=0.160 kind=room bar=1.007x0.197 aspect=5.112 corridor=0.624 room=1.372
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.087 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.107 m), carries it into the room (half side 0.686 m >= 0.617 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.654 m past it), where a bar at its start yaw (along x, 1.007 m long) overlaps the walls of the 0.624 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 137382 nodes expanded)
name: piano_test_024
bounds: [-0.836, -2.625, 2.821, 0.836]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [2.431, -0.000]
object: {name: bar, shape: {box: [1.007, 0.197, 0.100]}, start: [1.598, -0.194], mass: 0.3}
goal: {center: [-0.000, -1.490], size: [0.604, 0.300]}
obstacles:
  - {shape: {box: [2.085, 0.100, 0.300]}, pose: [1.729, 0.362]}
  - {shape: {box: [2.085, 0.100, 0.300]}, pose: [1.729, -0.362]}
  - {shape: {box: [0.100, 0.624, 0.300]}, pose: [2.721, -0.000]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.736, 0.549]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.736, -0.549]}
  - {shape: {box: [1.572, 0.100, 0.300]}, pose: [-0.000, 0.736]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [-0.736, -0.000]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [0.549, -0.736]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [-0.549, -0.736]}
  - {shape: {box: [0.100, 1.789, 0.300]}, pose: [0.362, -1.581]}
  - {shape: {box: [0.100, 1.789, 0.300]}, pose: [-0.362, -1.581]}
  - {shape: {box: [0.824, 0.100, 0.300]}, pose: [-0.000, -2.525]}
