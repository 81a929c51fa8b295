# piano_test3_026: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000029: agent_radius=0.240 kind=bend bar=0.802x0.085 aspect=9.435 corridor=0.660 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.551 m past it), where a bar at its start yaw (along x, 0.802 m long) overlaps the walls of the 0.660 m leg: no placement unturned is in the goal
name: piano_test3_026_2dof
bounds: [-2.486, -0.480, 0.480, 2.209]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.016, 0.000]
object: {name: bar, shape: {box: [0.802, 0.085, 0.100]}, start: [-1.205, -0.268], mass: 0.3}
goal: {center: [0.000, 1.031], size: [0.640, 0.300]}
obstacles:
  - {shape: {box: [2.106, 0.100, 0.300]}, pose: [-1.383, -0.380]}
  - {shape: {box: [2.106, 0.100, 0.300]}, pose: [-1.383, 0.380]}
  - {shape: {box: [0.100, 0.660, 0.300]}, pose: [-2.386, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.380, -0.380]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.380, 0.380]}
  - {shape: {box: [0.860, 0.100, 0.300]}, pose: [0.000, -0.380]}
  - {shape: {box: [0.100, 0.860, 0.300]}, pose: [0.380, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.380, 0.380]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.380, 0.380]}
  - {shape: {box: [0.100, 1.729, 0.300]}, pose: [-0.380, 1.195]}
  - {shape: {box: [0.100, 1.729, 0.300]}, pose: [0.380, 1.195]}
  - {shape: {box: [0.860, 0.100, 0.300]}, pose: [0.000, 2.109]}
