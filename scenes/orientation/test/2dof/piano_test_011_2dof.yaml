# piano_test_011: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000012: agent_radius=0.150 kind=bend bar=0.973x0.114 aspect=8.535 corridor=0.510 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.637 m past it), where a bar at its start yaw (along x, 0.973 m long) overlaps the walls of the 0.510 m leg: no placement unturned is in the goal
name: piano_test_011_2dof
bounds: [-0.405, -0.405, 2.497, 2.345]
robot: robots/disc_agent_r150.urdf
agent_start: [2.117, 0.000]
object: {name: bar, shape: {box: [0.973, 0.114, 0.100]}, start: [1.311, 0.178], mass: 0.3}
goal: {center: [-0.000, 1.042], size: [0.490, 0.300]}
obstacles:
  - {shape: {box: [2.192, 0.100, 0.300]}, pose: [1.351, -0.305]}
  - {shape: {box: [2.192, 0.100, 0.300]}, pose: [1.351, 0.305]}
  - {shape: {box: [0.100, 0.510, 0.300]}, pose: [2.397, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.305, -0.305]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.305, 0.305]}
  - {shape: {box: [0.710, 0.100, 0.300]}, pose: [-0.000, -0.305]}
  - {shape: {box: [0.100, 0.710, 0.300]}, pose: [-0.305, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.305, 0.305]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.305, 0.305]}
  - {shape: {box: [0.100, 1.940, 0.300]}, pose: [0.305, 1.225]}
  - {shape: {box: [0.100, 1.940, 0.300]}, pose: [-0.305, 1.225]}
  - {shape: {box: [0.710, 0.100, 0.300]}, pose: [-0.000, 2.245]}
