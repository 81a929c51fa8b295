# piano_test2_036: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000040: agent_radius=0.120 kind=room bar=0.699x0.073 aspect=9.575 corridor=0.430 room=1.000
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.500 m past it), where a bar at its start yaw (along x, 0.699 m long) overlaps the walls of the 0.430 m leg: no placement unturned is in the goal
name: piano_test2_036_2dof
bounds: [-0.650, -2.172, 2.171, 0.650]
robot: robots/disc_agent_r120.urdf
agent_start: [1.821, -0.000]
object: {name: bar, shape: {box: [0.699, 0.073, 0.100]}, start: [1.182, -0.159], mass: 0.3}
goal: {center: [-0.000, -1.150], size: [0.410, 0.300]}
obstacles:
  - {shape: {box: [1.621, 0.100, 0.300]}, pose: [1.311, 0.265]}
  - {shape: {box: [1.621, 0.100, 0.300]}, pose: [1.311, -0.265]}
  - {shape: {box: [0.100, 0.430, 0.300]}, pose: [2.071, -0.000]}
  - {shape: {box: [0.100, 0.385, 0.300]}, pose: [0.550, 0.408]}
  - {shape: {box: [0.100, 0.385, 0.300]}, pose: [0.550, -0.408]}
  - {shape: {box: [1.200, 0.100, 0.300]}, pose: [-0.000, 0.550]}
  - {shape: {box: [0.100, 1.200, 0.300]}, pose: [-0.550, -0.000]}
  - {shape: {box: [0.385, 0.100, 0.300]}, pose: [0.408, -0.550]}
  - {shape: {box: [0.385, 0.100, 0.300]}, pose: [-0.408, -0.550]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [0.265, -1.261]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [-0.265, -1.261]}
  - {shape: {box: [0.630, 0.100, 0.300]}, pose: [-0.000, -2.072]}
