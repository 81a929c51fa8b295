# piano_test3_047: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000052: agent_radius=0.230 kind=room bar=0.831x0.181 aspect=4.591 corridor=0.722 room=1.408
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.566 m past it), where a bar at its start yaw (along x, 0.831 m long) overlaps the walls of the 0.722 m leg: no placement unturned is in the goal
name: piano_test3_047_2dof
bounds: [-0.854, -0.854, 2.926, 2.473]
robot: robots/disc_agent_r230.urdf
agent_start: [2.466, 0.000]
object: {name: bar, shape: {box: [0.831, 0.181, 0.100]}, start: [1.650, -0.250], mass: 0.3}
goal: {center: [-0.000, 1.420], size: [0.702, 0.300]}
obstacles:
  - {shape: {box: [2.172, 0.100, 0.300]}, pose: [1.790, -0.411]}
  - {shape: {box: [2.172, 0.100, 0.300]}, pose: [1.790, 0.411]}
  - {shape: {box: [0.100, 0.722, 0.300]}, pose: [2.826, 0.000]}
  - {shape: {box: [0.100, 0.443, 0.300]}, pose: [0.754, -0.583]}
  - {shape: {box: [0.100, 0.443, 0.300]}, pose: [0.754, 0.583]}
  - {shape: {box: [1.608, 0.100, 0.300]}, pose: [-0.000, -0.754]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [-0.754, 0.000]}
  - {shape: {box: [0.443, 0.100, 0.300]}, pose: [0.583, 0.754]}
  - {shape: {box: [0.443, 0.100, 0.300]}, pose: [-0.583, 0.754]}
  - {shape: {box: [0.100, 1.619, 0.300]}, pose: [0.411, 1.514]}
  - {shape: {box: [0.100, 1.619, 0.300]}, pose: [-0.411, 1.514]}
  - {shape: {box: [0.922, 0.100, 0.300]}, pose: [-0.000, 2.373]}
