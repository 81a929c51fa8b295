# piano_test_053: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000060: agent_radius=0.250 kind=room bar=0.960x0.168 aspect=5.714 corridor=0.766 room=1.398
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.630 m past it), where a bar at its start yaw (along x, 0.960 m long) overlaps the walls of the 0.766 m leg: no placement unturned is in the goal
name: piano_test_053_2dof
bounds: [-0.849, -2.508, 3.131, 0.849]
robot: robots/disc_agent_r250.urdf
agent_start: [2.651, -0.000]
object: {name: bar, shape: {box: [0.960, 0.168, 0.100]}, start: [1.751, 0.279], mass: 0.3}
goal: {center: [-0.000, -1.479], size: [0.746, 0.300]}
obstacles:
  - {shape: {box: [2.382, 0.100, 0.300]}, pose: [1.890, 0.433]}
  - {shape: {box: [2.382, 0.100, 0.300]}, pose: [1.890, -0.433]}
  - {shape: {box: [0.100, 0.766, 0.300]}, pose: [3.031, -0.000]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.749, 0.591]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.749, -0.591]}
  - {shape: {box: [1.598, 0.100, 0.300]}, pose: [-0.000, 0.749]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [-0.749, -0.000]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [0.591, -0.749]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [-0.591, -0.749]}
  - {shape: {box: [0.100, 1.659, 0.300]}, pose: [0.433, -1.529]}
  - {shape: {box: [0.100, 1.659, 0.300]}, pose: [-0.433, -1.529]}
  - {shape: {box: [0.966, 0.100, 0.300]}, pose: [-0.000, -2.408]}
