# piano_test_024: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000028: agent_radius=0.160 kind=room bar=1.007x0.197 aspect=5.112 corridor=0.624 room=1.372
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.654 m past it), where a bar at its start yaw (along x, 1.007 m long) overlaps the walls of the 0.624 m leg: no placement unturned is in the goal
name: piano_test_024_2dof
bounds: [-0.836, -2.625, 2.821, 0.836]
robot: robots/disc_agent_r160.urdf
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
