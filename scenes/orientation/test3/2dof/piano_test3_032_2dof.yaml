# piano_test3_032: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000035: agent_radius=0.210 kind=room bar=0.853x0.143 aspect=5.965 corridor=0.684 room=1.228
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.577 m past it), where a bar at its start yaw (along x, 0.853 m long) overlaps the walls of the 0.684 m leg: no placement unturned is in the goal
name: piano_test3_032_2dof
bounds: [-0.764, -2.579, 2.874, 0.764]
robot: robots/disc_agent_r210.urdf
agent_start: [2.434, -0.000]
object: {name: bar, shape: {box: [0.853, 0.143, 0.100]}, start: [1.628, -0.251], mass: 0.3}
goal: {center: [-0.000, -1.341], size: [0.664, 0.300]}
obstacles:
  - {shape: {box: [2.210, 0.100, 0.300]}, pose: [1.719, 0.392]}
  - {shape: {box: [2.210, 0.100, 0.300]}, pose: [1.719, -0.392]}
  - {shape: {box: [0.100, 0.684, 0.300]}, pose: [2.774, -0.000]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.664, 0.528]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.664, -0.528]}
  - {shape: {box: [1.428, 0.100, 0.300]}, pose: [-0.000, 0.664]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [-0.664, -0.000]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [0.528, -0.664]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [-0.528, -0.664]}
  - {shape: {box: [0.100, 1.815, 0.300]}, pose: [0.392, -1.521]}
  - {shape: {box: [0.100, 1.815, 0.300]}, pose: [-0.392, -1.521]}
  - {shape: {box: [0.884, 0.100, 0.300]}, pose: [-0.000, -2.479]}
