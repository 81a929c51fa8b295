# piano_test2_020: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000024: agent_radius=0.220 kind=room bar=0.820x0.089 aspect=9.213 corridor=0.653 room=1.310
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.560 m past it), where a bar at its start yaw (along x, 0.820 m long) overlaps the walls of the 0.653 m leg: no placement unturned is in the goal
name: piano_test2_020_2dof
bounds: [-2.941, -2.261, 0.805, 0.805]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.491, -0.000]
object: {name: bar, shape: {box: [0.820, 0.089, 0.100]}, start: [-1.691, -0.262], mass: 0.3}
goal: {center: [0.000, -1.365], size: [0.633, 0.300]}
obstacles:
  - {shape: {box: [2.236, 0.100, 0.300]}, pose: [-1.773, 0.377]}
  - {shape: {box: [2.236, 0.100, 0.300]}, pose: [-1.773, -0.377]}
  - {shape: {box: [0.100, 0.653, 0.300]}, pose: [-2.841, -0.000]}
  - {shape: {box: [0.100, 0.429, 0.300]}, pose: [-0.705, 0.541]}
  - {shape: {box: [0.100, 0.429, 0.300]}, pose: [-0.705, -0.541]}
  - {shape: {box: [1.510, 0.100, 0.300]}, pose: [0.000, 0.705]}
  - {shape: {box: [0.100, 1.510, 0.300]}, pose: [0.705, -0.000]}
  - {shape: {box: [0.429, 0.100, 0.300]}, pose: [-0.541, -0.705]}
  - {shape: {box: [0.429, 0.100, 0.300]}, pose: [0.541, -0.705]}
  - {shape: {box: [0.100, 1.456, 0.300]}, pose: [-0.377, -1.383]}
  - {shape: {box: [0.100, 1.456, 0.300]}, pose: [0.377, -1.383]}
  - {shape: {box: [0.853, 0.100, 0.300]}, pose: [0.000, -2.161]}
