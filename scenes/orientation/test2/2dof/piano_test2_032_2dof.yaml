# piano_test2_032: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000036: agent_radius=0.210 kind=room bar=1.171x0.140 aspect=8.364 corridor=0.659 room=1.482
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.736 m past it), where a bar at its start yaw (along x, 1.171 m long) overlaps the walls of the 0.659 m leg: no placement unturned is in the goal
name: piano_test2_032_2dof
bounds: [-0.891, -2.839, 3.103, 0.891]
robot: robots/disc_agent_r210.urdf
agent_start: [2.663, -0.000]
object: {name: bar, shape: {box: [1.171, 0.140, 0.100]}, start: [1.698, 0.240], mass: 0.3}
goal: {center: [-0.000, -1.627], size: [0.639, 0.300]}
obstacles:
  - {shape: {box: [2.312, 0.100, 0.300]}, pose: [1.897, 0.380]}
  - {shape: {box: [2.312, 0.100, 0.300]}, pose: [1.897, -0.380]}
  - {shape: {box: [0.100, 0.659, 0.300]}, pose: [3.003, -0.000]}
  - {shape: {box: [0.100, 0.511, 0.300]}, pose: [0.791, 0.585]}
  - {shape: {box: [0.100, 0.511, 0.300]}, pose: [0.791, -0.585]}
  - {shape: {box: [1.682, 0.100, 0.300]}, pose: [-0.000, 0.791]}
  - {shape: {box: [0.100, 1.682, 0.300]}, pose: [-0.791, -0.000]}
  - {shape: {box: [0.511, 0.100, 0.300]}, pose: [0.585, -0.791]}
  - {shape: {box: [0.511, 0.100, 0.300]}, pose: [-0.585, -0.791]}
  - {shape: {box: [0.100, 1.948, 0.300]}, pose: [0.380, -1.715]}
  - {shape: {box: [0.100, 1.948, 0.300]}, pose: [-0.380, -1.715]}
  - {shape: {box: [0.859, 0.100, 0.300]}, pose: [-0.000, -2.739]}
