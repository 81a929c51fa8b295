# piano_test_033: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000038: agent_radius=0.100 kind=room bar=1.059x0.112 aspect=9.455 corridor=0.396 room=1.424
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.679 m past it), where a bar at its start yaw (along x, 1.059 m long) overlaps the walls of the 0.396 m leg: no placement unturned is in the goal
name: piano_test_033_2dof
bounds: [-3.113, -0.862, 0.862, 2.651]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.783, 0.000]
object: {name: bar, shape: {box: [1.059, 0.112, 0.100]}, start: [-1.983, -0.122], mass: 0.3}
goal: {center: [0.000, 1.541], size: [0.376, 0.300]}
obstacles:
  - {shape: {box: [2.351, 0.100, 0.300]}, pose: [-1.888, -0.248]}
  - {shape: {box: [2.351, 0.100, 0.300]}, pose: [-1.888, 0.248]}
  - {shape: {box: [0.100, 0.396, 0.300]}, pose: [-3.013, 0.000]}
  - {shape: {box: [0.100, 0.614, 0.300]}, pose: [-0.762, -0.505]}
  - {shape: {box: [0.100, 0.614, 0.300]}, pose: [-0.762, 0.505]}
  - {shape: {box: [1.624, 0.100, 0.300]}, pose: [0.000, -0.762]}
  - {shape: {box: [0.100, 1.624, 0.300]}, pose: [0.762, 0.000]}
  - {shape: {box: [0.614, 0.100, 0.300]}, pose: [-0.505, 0.762]}
  - {shape: {box: [0.614, 0.100, 0.300]}, pose: [0.505, 0.762]}
  - {shape: {box: [0.100, 1.789, 0.300]}, pose: [-0.248, 1.607]}
  - {shape: {box: [0.100, 1.789, 0.300]}, pose: [0.248, 1.607]}
  - {shape: {box: [0.596, 0.100, 0.300]}, pose: [0.000, 2.551]}
