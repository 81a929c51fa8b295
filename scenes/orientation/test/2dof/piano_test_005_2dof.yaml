# piano_test_005: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000005: agent_radius=0.180 kind=room bar=0.945x0.103 aspect=9.175 corridor=0.614 room=1.362
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.623 m past it), where a bar at its start yaw (along x, 0.945 m long) overlaps the walls of the 0.614 m leg: no placement unturned is in the goal
name: piano_test_005_2dof
bounds: [-0.831, -0.831, 3.132, 2.577]
robot: robots/disc_agent_r180.urdf
agent_start: [2.722, 0.000]
object: {name: bar, shape: {box: [0.945, 0.103, 0.100]}, start: [1.900, 0.236], mass: 0.3}
goal: {center: [-0.000, 1.454], size: [0.594, 0.300]}
obstacles:
  - {shape: {box: [2.401, 0.100, 0.300]}, pose: [1.882, -0.357]}
  - {shape: {box: [2.401, 0.100, 0.300]}, pose: [1.882, 0.357]}
  - {shape: {box: [0.100, 0.614, 0.300]}, pose: [3.032, 0.000]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.731, -0.544]}
  - {shape: {box: [0.100, 0.474, 0.300]}, pose: [0.731, 0.544]}
  - {shape: {box: [1.562, 0.100, 0.300]}, pose: [-0.000, -0.731]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [-0.731, 0.000]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [0.544, 0.731]}
  - {shape: {box: [0.474, 0.100, 0.300]}, pose: [-0.544, 0.731]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [0.357, 1.554]}
  - {shape: {box: [0.100, 1.746, 0.300]}, pose: [-0.357, 1.554]}
  - {shape: {box: [0.814, 0.100, 0.300]}, pose: [-0.000, 2.477]}
