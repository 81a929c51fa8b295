# piano_test_070: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000078: agent_radius=0.220 kind=bend bar=0.908x0.109 aspect=8.330 corridor=0.671 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.605 m past it), where a bar at its start yaw (along x, 0.908 m long) overlaps the walls of the 0.671 m leg: no placement unturned is in the goal
name: piano_test_070_2dof
bounds: [-0.486, -0.486, 2.413, 2.258]
robot: robots/disc_agent_r220.urdf
agent_start: [1.963, 0.000]
object: {name: bar, shape: {box: [0.908, 0.109, 0.100]}, start: [1.119, -0.261], mass: 0.3}
goal: {center: [-0.000, 1.090], size: [0.651, 0.300]}
obstacles:
  - {shape: {box: [2.027, 0.100, 0.300]}, pose: [1.349, -0.386]}
  - {shape: {box: [2.027, 0.100, 0.300]}, pose: [1.349, 0.386]}
  - {shape: {box: [0.100, 0.671, 0.300]}, pose: [2.313, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.386, -0.386]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.386, 0.386]}
  - {shape: {box: [0.871, 0.100, 0.300]}, pose: [-0.000, -0.386]}
  - {shape: {box: [0.100, 0.871, 0.300]}, pose: [-0.386, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.386, 0.386]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.386, 0.386]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [0.386, 1.222]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [-0.386, 1.222]}
  - {shape: {box: [0.871, 0.100, 0.300]}, pose: [-0.000, 2.157]}
