# piano_test_041: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000047: agent_radius=0.120 kind=room bar=0.671x0.069 aspect=9.725 corridor=0.456 room=1.006
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.486 m past it), where a bar at its start yaw (along x, 0.671 m long) overlaps the walls of the 0.456 m leg: no placement unturned is in the goal
name: piano_test_041_2dof
bounds: [-2.409, -2.021, 0.653, 0.653]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.059, -0.000]
object: {name: bar, shape: {box: [0.671, 0.069, 0.100]}, start: [-1.434, -0.174], mass: 0.3}
goal: {center: [0.000, -1.139], size: [0.436, 0.300]}
obstacles:
  - {shape: {box: [1.856, 0.100, 0.300]}, pose: [-1.431, 0.278]}
  - {shape: {box: [1.856, 0.100, 0.300]}, pose: [-1.431, -0.278]}
  - {shape: {box: [0.100, 0.456, 0.300]}, pose: [-2.309, -0.000]}
  - {shape: {box: [0.100, 0.375, 0.300]}, pose: [-0.553, 0.416]}
  - {shape: {box: [0.100, 0.375, 0.300]}, pose: [-0.553, -0.416]}
  - {shape: {box: [1.206, 0.100, 0.300]}, pose: [0.000, 0.553]}
  - {shape: {box: [0.100, 1.206, 0.300]}, pose: [0.553, -0.000]}
  - {shape: {box: [0.375, 0.100, 0.300]}, pose: [-0.416, -0.553]}
  - {shape: {box: [0.375, 0.100, 0.300]}, pose: [0.416, -0.553]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [-0.278, -1.187]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [0.278, -1.187]}
  - {shape: {box: [0.656, 0.100, 0.300]}, pose: [0.000, -1.921]}
