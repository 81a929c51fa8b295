# piano_test2_018: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000022: agent_radius=0.150 kind=room bar=0.879x0.112 aspect=7.848 corridor=0.536 room=1.176
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.590 m past it), where a bar at its start yaw (along x, 0.879 m long) overlaps the walls of the 0.536 m leg: no placement unturned is in the goal
name: piano_test2_018_2dof
bounds: [-2.626, -2.517, 0.738, 0.738]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.246, -0.000]
object: {name: bar, shape: {box: [0.879, 0.112, 0.100]}, start: [-1.487, 0.192], mass: 0.3}
goal: {center: [0.000, -1.328], size: [0.516, 0.300]}
obstacles:
  - {shape: {box: [1.988, 0.100, 0.300]}, pose: [-1.582, 0.318]}
  - {shape: {box: [1.988, 0.100, 0.300]}, pose: [-1.582, -0.318]}
  - {shape: {box: [0.100, 0.536, 0.300]}, pose: [-2.526, -0.000]}
  - {shape: {box: [0.100, 0.420, 0.300]}, pose: [-0.638, 0.478]}
  - {shape: {box: [0.100, 0.420, 0.300]}, pose: [-0.638, -0.478]}
  - {shape: {box: [1.376, 0.100, 0.300]}, pose: [0.000, 0.638]}
  - {shape: {box: [0.100, 1.376, 0.300]}, pose: [0.638, -0.000]}
  - {shape: {box: [0.420, 0.100, 0.300]}, pose: [-0.478, -0.638]}
  - {shape: {box: [0.420, 0.100, 0.300]}, pose: [0.478, -0.638]}
  - {shape: {box: [0.100, 1.779, 0.300]}, pose: [-0.318, -1.478]}
  - {shape: {box: [0.100, 1.779, 0.300]}, pose: [0.318, -1.478]}
  - {shape: {box: [0.736, 0.100, 0.300]}, pose: [0.000, -2.417]}
