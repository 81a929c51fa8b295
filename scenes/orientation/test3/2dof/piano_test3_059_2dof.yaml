# piano_test3_059: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000065: agent_radius=0.210 kind=room bar=0.951x0.114 aspect=8.342 corridor=0.664 room=1.256
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.626 m past it), where a bar at its start yaw (along x, 0.951 m long) overlaps the walls of the 0.664 m leg: no placement unturned is in the goal
name: piano_test3_059_2dof
bounds: [-0.778, -2.418, 2.670, 0.778]
robot: robots/disc_agent_r210.urdf
agent_start: [2.230, -0.000]
object: {name: bar, shape: {box: [0.951, 0.114, 0.100]}, start: [1.375, 0.255], mass: 0.3}
goal: {center: [-0.000, -1.404], size: [0.644, 0.300]}
obstacles:
  - {shape: {box: [1.992, 0.100, 0.300]}, pose: [1.624, 0.382]}
  - {shape: {box: [1.992, 0.100, 0.300]}, pose: [1.624, -0.382]}
  - {shape: {box: [0.100, 0.664, 0.300]}, pose: [2.570, -0.000]}
  - {shape: {box: [0.100, 0.396, 0.300]}, pose: [0.678, 0.530]}
  - {shape: {box: [0.100, 0.396, 0.300]}, pose: [0.678, -0.530]}
  - {shape: {box: [1.456, 0.100, 0.300]}, pose: [-0.000, 0.678]}
  - {shape: {box: [0.100, 1.456, 0.300]}, pose: [-0.678, -0.000]}
  - {shape: {box: [0.396, 0.100, 0.300]}, pose: [0.530, -0.678]}
  - {shape: {box: [0.396, 0.100, 0.300]}, pose: [-0.530, -0.678]}
  - {shape: {box: [0.100, 1.640, 0.300]}, pose: [0.382, -1.448]}
  - {shape: {box: [0.100, 1.640, 0.300]}, pose: [-0.382, -1.448]}
  - {shape: {box: [0.864, 0.100, 0.300]}, pose: [-0.000, -2.318]}
