# piano_test_036: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000041: agent_radius=0.190 kind=bend bar=0.938x0.134 aspect=7.000 corridor=0.623 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.619 m past it), where a bar at its start yaw (along x, 0.938 m long) overlaps the walls of the 0.623 m leg: no placement unturned is in the goal
name: piano_test_036_2dof
bounds: [-0.461, -0.461, 2.343, 2.087]
robot: robots/disc_agent_r190.urdf
agent_start: [1.923, 0.000]
object: {name: bar, shape: {box: [0.938, 0.134, 0.100]}, start: [1.095, 0.225], mass: 0.3}
goal: {center: [-0.000, 1.081], size: [0.603, 0.300]}
obstacles:
  - {shape: {box: [1.982, 0.100, 0.300]}, pose: [1.303, -0.362]}
  - {shape: {box: [1.982, 0.100, 0.300]}, pose: [1.303, 0.362]}
  - {shape: {box: [0.100, 0.623, 0.300]}, pose: [2.244, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.362, -0.362]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.362, 0.362]}
  - {shape: {box: [0.823, 0.100, 0.300]}, pose: [-0.000, -0.362]}
  - {shape: {box: [0.100, 0.823, 0.300]}, pose: [-0.362, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.362, 0.362]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.362, 0.362]}
  - {shape: {box: [0.100, 1.625, 0.300]}, pose: [0.362, 1.124]}
  - {shape: {box: [0.100, 1.625, 0.300]}, pose: [-0.362, 1.124]}
  - {shape: {box: [0.823, 0.100, 0.300]}, pose: [-0.000, 1.987]}
