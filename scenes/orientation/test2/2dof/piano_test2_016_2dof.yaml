# piano_test2_016: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000020: agent_radius=0.150 kind=room bar=0.823x0.118 aspect=6.975 corridor=0.571 room=1.212
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.562 m past it), where a bar at its start yaw (along x, 0.823 m long) overlaps the walls of the 0.571 m leg: no placement unturned is in the goal
name: piano_test2_016_2dof
bounds: [-0.756, -2.421, 2.565, 0.756]
robot: robots/disc_agent_r150.urdf
agent_start: [2.185, -0.000]
object: {name: bar, shape: {box: [0.823, 0.118, 0.100]}, start: [1.454, 0.207], mass: 0.3}
goal: {center: [-0.000, -1.318], size: [0.551, 0.300]}
obstacles:
  - {shape: {box: [1.909, 0.100, 0.300]}, pose: [1.561, 0.335]}
  - {shape: {box: [1.909, 0.100, 0.300]}, pose: [1.561, -0.335]}
  - {shape: {box: [0.100, 0.571, 0.300]}, pose: [2.465, -0.000]}
  - {shape: {box: [0.100, 0.421, 0.300]}, pose: [0.656, 0.496]}
  - {shape: {box: [0.100, 0.421, 0.300]}, pose: [0.656, -0.496]}
  - {shape: {box: [1.412, 0.100, 0.300]}, pose: [-0.000, 0.656]}
  - {shape: {box: [0.100, 1.412, 0.300]}, pose: [-0.656, -0.000]}
  - {shape: {box: [0.421, 0.100, 0.300]}, pose: [0.496, -0.656]}
  - {shape: {box: [0.421, 0.100, 0.300]}, pose: [-0.496, -0.656]}
  - {shape: {box: [0.100, 1.665, 0.300]}, pose: [0.335, -1.439]}
  - {shape: {box: [0.100, 1.665, 0.300]}, pose: [-0.335, -1.439]}
  - {shape: {box: [0.771, 0.100, 0.300]}, pose: [-0.000, -2.321]}
