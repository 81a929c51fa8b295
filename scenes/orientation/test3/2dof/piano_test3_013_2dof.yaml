# piano_test3_013: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000014: agent_radius=0.110 kind=room bar=0.728x0.074 aspect=9.838 corridor=0.405 room=1.080
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.514 m past it), where a bar at its start yaw (along x, 0.728 m long) overlaps the walls of the 0.405 m leg: no placement unturned is in the goal
name: piano_test3_013_2dof
bounds: [-0.690, -2.122, 2.178, 0.690]
robot: robots/disc_agent_r110.urdf
agent_start: [1.838, -0.000]
object: {name: bar, shape: {box: [0.728, 0.074, 0.100]}, start: [1.194, 0.146], mass: 0.3}
goal: {center: [-0.000, -1.204], size: [0.385, 0.300]}
obstacles:
  - {shape: {box: [1.588, 0.100, 0.300]}, pose: [1.334, 0.253]}
  - {shape: {box: [1.588, 0.100, 0.300]}, pose: [1.334, -0.253]}
  - {shape: {box: [0.100, 0.405, 0.300]}, pose: [2.078, -0.000]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.590, 0.421]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.590, -0.421]}
  - {shape: {box: [1.280, 0.100, 0.300]}, pose: [-0.000, 0.590]}
  - {shape: {box: [0.100, 1.280, 0.300]}, pose: [-0.590, -0.000]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [0.421, -0.590]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [-0.421, -0.590]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [0.253, -1.256]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [-0.253, -1.256]}
  - {shape: {box: [0.605, 0.100, 0.300]}, pose: [-0.000, -2.022]}
