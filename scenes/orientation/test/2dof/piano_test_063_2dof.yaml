# piano_test_063: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000070: agent_radius=0.140 kind=room bar=1.050x0.124 aspect=8.468 corridor=0.545 room=1.412
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.675 m past it), where a bar at its start yaw (along x, 1.050 m long) overlaps the walls of the 0.545 m leg: no placement unturned is in the goal
name: piano_test_063_2dof
bounds: [-0.856, -0.856, 2.832, 2.788]
robot: robots/disc_agent_r140.urdf
agent_start: [2.462, 0.000]
object: {name: bar, shape: {box: [1.050, 0.124, 0.100]}, start: [1.627, -0.191], mass: 0.3}
goal: {center: [-0.000, 1.531], size: [0.525, 0.300]}
obstacles:
  - {shape: {box: [2.076, 0.100, 0.300]}, pose: [1.744, -0.323]}
  - {shape: {box: [2.076, 0.100, 0.300]}, pose: [1.744, 0.323]}
  - {shape: {box: [0.100, 0.545, 0.300]}, pose: [2.732, 0.000]}
  - {shape: {box: [0.100, 0.533, 0.300]}, pose: [0.756, -0.539]}
  - {shape: {box: [0.100, 0.533, 0.300]}, pose: [0.756, 0.539]}
  - {shape: {box: [1.612, 0.100, 0.300]}, pose: [-0.000, -0.756]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [-0.756, 0.000]}
  - {shape: {box: [0.533, 0.100, 0.300]}, pose: [0.539, 0.756]}
  - {shape: {box: [0.533, 0.100, 0.300]}, pose: [-0.539, 0.756]}
  - {shape: {box: [0.100, 1.932, 0.300]}, pose: [0.323, 1.672]}
  - {shape: {box: [0.100, 1.932, 0.300]}, pose: [-0.323, 1.672]}
  - {shape: {box: [0.745, 0.100, 0.300]}, pose: [-0.000, 2.688]}
