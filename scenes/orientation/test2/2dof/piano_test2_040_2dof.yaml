# piano_test2_040: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000044: agent_radius=0.140 kind=bend bar=0.710x0.071 aspect=10.000 corridor=0.463 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.505 m past it), where a bar at its start yaw (along x, 0.710 m long) overlaps the walls of the 0.463 m leg: no placement unturned is in the goal
name: piano_test2_040_2dof
bounds: [-2.323, -1.700, 0.382, 0.382]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.952, -0.000]
object: {name: bar, shape: {box: [0.710, 0.071, 0.100]}, start: [-1.287, -0.176], mass: 0.3}
goal: {center: [0.000, -0.887], size: [0.443, 0.300]}
obstacles:
  - {shape: {box: [2.041, 0.100, 0.300]}, pose: [-1.252, 0.282]}
  - {shape: {box: [2.041, 0.100, 0.300]}, pose: [-1.252, -0.282]}
  - {shape: {box: [0.100, 0.463, 0.300]}, pose: [-2.223, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.282, 0.282]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.282, -0.282]}
  - {shape: {box: [0.663, 0.100, 0.300]}, pose: [0.000, 0.282]}
  - {shape: {box: [0.100, 0.663, 0.300]}, pose: [0.282, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.282, -0.282]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.282, -0.282]}
  - {shape: {box: [0.100, 1.318, 0.300]}, pose: [-0.282, -0.891]}
  - {shape: {box: [0.100, 1.318, 0.300]}, pose: [0.282, -0.891]}
  - {shape: {box: [0.663, 0.100, 0.300]}, pose: [0.000, -1.600]}
