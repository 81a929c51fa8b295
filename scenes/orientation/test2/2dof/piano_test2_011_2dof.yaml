# piano_test2_011: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000014: agent_radius=0.120 kind=room bar=0.885x0.194 aspect=4.562 corridor=0.537 room=1.332
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.593 m past it), where a bar at its start yaw (along x, 0.885 m long) overlaps the walls of the 0.537 m leg: no placement unturned is in the goal
name: piano_test2_011_2dof
bounds: [-0.816, -2.701, 2.933, 0.816]
robot: robots/disc_agent_r120.urdf
agent_start: [2.583, -0.000]
object: {name: bar, shape: {box: [0.885, 0.194, 0.100]}, start: [1.851, -0.152], mass: 0.3}
goal: {center: [-0.000, -1.409], size: [0.517, 0.300]}
obstacles:
  - {shape: {box: [2.217, 0.100, 0.300]}, pose: [1.775, 0.319]}
  - {shape: {box: [2.217, 0.100, 0.300]}, pose: [1.775, -0.319]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [2.833, -0.000]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [0.716, 0.517]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [0.716, -0.517]}
  - {shape: {box: [1.532, 0.100, 0.300]}, pose: [-0.000, 0.716]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [-0.716, -0.000]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [0.517, -0.716]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [-0.517, -0.716]}
  - {shape: {box: [0.100, 1.885, 0.300]}, pose: [0.319, -1.609]}
  - {shape: {box: [0.100, 1.885, 0.300]}, pose: [-0.319, -1.609]}
  - {shape: {box: [0.737, 0.100, 0.300]}, pose: [-0.000, -2.601]}
