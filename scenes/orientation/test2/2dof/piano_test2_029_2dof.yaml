# piano_test2_029: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000033: agent_radius=0.150 kind=bend bar=0.877x0.099 aspect=8.859 corridor=0.551 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.589 m past it), where a bar at its start yaw (along x, 0.877 m long) overlaps the walls of the 0.551 m leg: no placement unturned is in the goal
name: piano_test2_029_2dof
bounds: [-0.426, -2.145, 2.558, 0.426]
robot: robots/disc_agent_r150.urdf
agent_start: [2.178, -0.000]
object: {name: bar, shape: {box: [0.877, 0.099, 0.100]}, start: [1.419, 0.206], mass: 0.3}
goal: {center: [-0.000, -1.014], size: [0.531, 0.300]}
obstacles:
  - {shape: {box: [2.232, 0.100, 0.300]}, pose: [1.392, 0.326]}
  - {shape: {box: [2.232, 0.100, 0.300]}, pose: [1.392, -0.326]}
  - {shape: {box: [0.100, 0.551, 0.300]}, pose: [2.458, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, 0.326]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, -0.326]}
  - {shape: {box: [0.751, 0.100, 0.300]}, pose: [-0.000, 0.326]}
  - {shape: {box: [0.100, 0.751, 0.300]}, pose: [-0.326, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, -0.326]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.326, -0.326]}
  - {shape: {box: [0.100, 1.720, 0.300]}, pose: [0.326, -1.136]}
  - {shape: {box: [0.100, 1.720, 0.300]}, pose: [-0.326, -1.136]}
  - {shape: {box: [0.751, 0.100, 0.300]}, pose: [-0.000, -2.046]}
