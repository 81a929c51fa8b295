# piano_test_014: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000017: agent_radius=0.250 kind=room bar=1.160x0.246 aspect=4.715 corridor=0.881 room=1.748
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.730 m past it), where a bar at its start yaw (along x, 1.160 m long) overlaps the walls of the 0.881 m leg: no placement unturned is in the goal
name: piano_test_014_2dof
bounds: [-1.024, -3.064, 3.425, 1.024]
robot: robots/disc_agent_r250.urdf
agent_start: [2.945, -0.000]
object: {name: bar, shape: {box: [1.160, 0.246, 0.100]}, start: [1.945, 0.298], mass: 0.3}
goal: {center: [-0.000, -1.754], size: [0.861, 0.300]}
obstacles:
  - {shape: {box: [2.501, 0.100, 0.300]}, pose: [2.125, 0.491]}
  - {shape: {box: [2.501, 0.100, 0.300]}, pose: [2.125, -0.491]}
  - {shape: {box: [0.100, 0.881, 0.300]}, pose: [3.325, -0.000]}
  - {shape: {box: [0.100, 0.534, 0.300]}, pose: [0.924, 0.707]}
  - {shape: {box: [0.100, 0.534, 0.300]}, pose: [0.924, -0.707]}
  - {shape: {box: [1.948, 0.100, 0.300]}, pose: [-0.000, 0.924]}
  - {shape: {box: [0.100, 1.948, 0.300]}, pose: [-0.924, -0.000]}
  - {shape: {box: [0.534, 0.100, 0.300]}, pose: [0.707, -0.924]}
  - {shape: {box: [0.534, 0.100, 0.300]}, pose: [-0.707, -0.924]}
  - {shape: {box: [0.100, 2.040, 0.300]}, pose: [0.491, -1.894]}
  - {shape: {box: [0.100, 2.040, 0.300]}, pose: [-0.491, -1.894]}
  - {shape: {box: [1.081, 0.100, 0.300]}, pose: [-0.000, -2.964]}
