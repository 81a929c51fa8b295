# piano_test_026: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000031: agent_radius=0.180 kind=bend bar=0.802x0.127 aspect=6.315 corridor=0.600 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.551 m past it), where a bar at its start yaw (along x, 0.802 m long) overlaps the walls of the 0.600 m leg: no placement unturned is in the goal
name: piano_test_026_2dof
bounds: [-2.316, -2.149, 0.450, 0.450]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.906, -0.000]
object: {name: bar, shape: {box: [0.802, 0.127, 0.100]}, start: [-1.155, -0.217], mass: 0.3}
goal: {center: [0.000, -1.001], size: [0.580, 0.300]}
obstacles:
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [-1.283, 0.350]}
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [-1.283, -0.350]}
  - {shape: {box: [0.100, 0.600, 0.300]}, pose: [-2.216, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.350, 0.350]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.350, -0.350]}
  - {shape: {box: [0.800, 0.100, 0.300]}, pose: [0.000, 0.350]}
  - {shape: {box: [0.100, 0.800, 0.300]}, pose: [0.350, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.350, -0.350]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.350, -0.350]}
  - {shape: {box: [0.100, 1.699, 0.300]}, pose: [-0.350, -1.150]}
  - {shape: {box: [0.100, 1.699, 0.300]}, pose: [0.350, -1.150]}
  - {shape: {box: [0.800, 0.100, 0.300]}, pose: [0.000, -2.049]}
