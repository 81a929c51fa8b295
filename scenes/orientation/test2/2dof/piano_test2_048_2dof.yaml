# piano_test2_048: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000054: agent_radius=0.130 kind=room bar=0.733x0.106 aspect=6.915 corridor=0.500 room=1.084
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.517 m past it), where a bar at its start yaw (along x, 0.733 m long) overlaps the walls of the 0.500 m leg: no placement unturned is in the goal
name: piano_test2_048_2dof
bounds: [-0.692, -2.045, 2.287, 0.692]
robot: robots/disc_agent_r130.urdf
agent_start: [1.927, -0.000]
object: {name: bar, shape: {box: [0.733, 0.106, 0.100]}, start: [1.261, 0.177], mass: 0.3}
goal: {center: [-0.000, -1.209], size: [0.480, 0.300]}
obstacles:
  - {shape: {box: [1.695, 0.100, 0.300]}, pose: [1.390, 0.300]}
  - {shape: {box: [1.695, 0.100, 0.300]}, pose: [1.390, -0.300]}
  - {shape: {box: [0.100, 0.500, 0.300]}, pose: [2.187, -0.000]}
  - {shape: {box: [0.100, 0.392, 0.300]}, pose: [0.592, 0.446]}
  - {shape: {box: [0.100, 0.392, 0.300]}, pose: [0.592, -0.446]}
  - {shape: {box: [1.284, 0.100, 0.300]}, pose: [-0.000, 0.592]}
  - {shape: {box: [0.100, 1.284, 0.300]}, pose: [-0.592, -0.000]}
  - {shape: {box: [0.392, 0.100, 0.300]}, pose: [0.446, -0.592]}
  - {shape: {box: [0.392, 0.100, 0.300]}, pose: [-0.446, -0.592]}
  - {shape: {box: [0.100, 1.353, 0.300]}, pose: [0.300, -1.219]}
  - {shape: {box: [0.100, 1.353, 0.300]}, pose: [-0.300, -1.219]}
  - {shape: {box: [0.700, 0.100, 0.300]}, pose: [-0.000, -1.945]}
