# piano_test3_042: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000046: agent_radius=0.180 kind=room bar=0.838x0.093 aspect=9.011 corridor=0.562 room=1.196
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.569 m past it), where a bar at its start yaw (along x, 0.838 m long) overlaps the walls of the 0.562 m leg: no placement unturned is in the goal
name: piano_test3_042_2dof
bounds: [-2.891, -0.748, 0.748, 2.402]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.481, 0.000]
object: {name: bar, shape: {box: [0.838, 0.093, 0.100]}, start: [-1.712, -0.215], mass: 0.3}
goal: {center: [0.000, 1.317], size: [0.542, 0.300]}
obstacles:
  - {shape: {box: [2.243, 0.100, 0.300]}, pose: [-1.719, -0.331]}
  - {shape: {box: [2.243, 0.100, 0.300]}, pose: [-1.719, 0.331]}
  - {shape: {box: [0.100, 0.562, 0.300]}, pose: [-2.791, 0.000]}
  - {shape: {box: [0.100, 0.417, 0.300]}, pose: [-0.648, -0.490]}
  - {shape: {box: [0.100, 0.417, 0.300]}, pose: [-0.648, 0.490]}
  - {shape: {box: [1.396, 0.100, 0.300]}, pose: [0.000, -0.648]}
  - {shape: {box: [0.100, 1.396, 0.300]}, pose: [0.648, 0.000]}
  - {shape: {box: [0.417, 0.100, 0.300]}, pose: [-0.490, 0.648]}
  - {shape: {box: [0.417, 0.100, 0.300]}, pose: [0.490, 0.648]}
  - {shape: {box: [0.100, 1.654, 0.300]}, pose: [-0.331, 1.425]}
  - {shape: {box: [0.100, 1.654, 0.300]}, pose: [0.331, 1.425]}
  - {shape: {box: [0.762, 0.100, 0.300]}, pose: [0.000, 2.302]}
