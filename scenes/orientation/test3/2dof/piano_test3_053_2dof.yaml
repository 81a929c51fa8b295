# piano_test3_053: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000058: agent_radius=0.110 kind=room bar=0.991x0.159 aspect=6.233 corridor=0.495 room=1.368
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.646 m past it), where a bar at its start yaw (along x, 0.991 m long) overlaps the walls of the 0.495 m leg: no placement unturned is in the goal
name: piano_test3_053_2dof
bounds: [-3.005, -2.605, 0.834, 0.834]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.665, -0.000]
object: {name: bar, shape: {box: [0.991, 0.159, 0.100]}, start: [-1.889, 0.148], mass: 0.3}
goal: {center: [0.000, -1.480], size: [0.475, 0.300]}
obstacles:
  - {shape: {box: [2.271, 0.100, 0.300]}, pose: [-1.820, 0.298]}
  - {shape: {box: [2.271, 0.100, 0.300]}, pose: [-1.820, -0.298]}
  - {shape: {box: [0.100, 0.495, 0.300]}, pose: [-2.905, -0.000]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [-0.734, 0.516]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [-0.734, -0.516]}
  - {shape: {box: [1.568, 0.100, 0.300]}, pose: [0.000, 0.734]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [0.734, -0.000]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [-0.516, -0.734]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [0.516, -0.734]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [-0.298, -1.570]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [0.298, -1.570]}
  - {shape: {box: [0.695, 0.100, 0.300]}, pose: [0.000, -2.505]}
