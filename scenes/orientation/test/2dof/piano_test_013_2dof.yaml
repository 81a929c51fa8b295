# piano_test_013: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000015: agent_radius=0.130 kind=bend bar=0.934x0.096 aspect=9.729 corridor=0.507 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.617 m past it), where a bar at its start yaw (along x, 0.934 m long) overlaps the walls of the 0.507 m leg: no placement unturned is in the goal
name: piano_test_013_2dof
bounds: [-0.404, -0.404, 2.546, 2.302]
robot: robots/disc_agent_r130.urdf
agent_start: [2.186, 0.000]
object: {name: bar, shape: {box: [0.934, 0.096, 0.100]}, start: [1.419, -0.186], mass: 0.3}
goal: {center: [-0.000, 1.021], size: [0.487, 0.300]}
obstacles:
  - {shape: {box: [2.243, 0.100, 0.300]}, pose: [1.375, -0.304]}
  - {shape: {box: [2.243, 0.100, 0.300]}, pose: [1.375, 0.304]}
  - {shape: {box: [0.100, 0.507, 0.300]}, pose: [2.446, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.304, -0.304]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.304, 0.304]}
  - {shape: {box: [0.707, 0.100, 0.300]}, pose: [-0.000, -0.304]}
  - {shape: {box: [0.100, 0.707, 0.300]}, pose: [-0.304, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.304, 0.304]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.304, 0.304]}
  - {shape: {box: [0.100, 1.899, 0.300]}, pose: [0.304, 1.203]}
  - {shape: {box: [0.100, 1.899, 0.300]}, pose: [-0.304, 1.203]}
  - {shape: {box: [0.707, 0.100, 0.300]}, pose: [-0.000, 2.202]}
