# piano_test_059: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000066: agent_radius=0.190 kind=room bar=1.131x0.278 aspect=4.068 corridor=0.784 room=1.626
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.715 m past it), where a bar at its start yaw (along x, 1.131 m long) overlaps the walls of the 0.784 m leg: no placement unturned is in the goal
name: piano_test_059_2dof
bounds: [-0.963, -2.983, 3.204, 0.963]
robot: robots/disc_agent_r190.urdf
agent_start: [2.784, -0.000]
object: {name: bar, shape: {box: [1.131, 0.278, 0.100]}, start: [1.859, -0.233], mass: 0.3}
goal: {center: [-0.000, -1.678], size: [0.764, 0.300]}
obstacles:
  - {shape: {box: [2.341, 0.100, 0.300]}, pose: [1.984, 0.442]}
  - {shape: {box: [2.341, 0.100, 0.300]}, pose: [1.984, -0.442]}
  - {shape: {box: [0.100, 0.784, 0.300]}, pose: [3.104, -0.000]}
  - {shape: {box: [0.100, 0.521, 0.300]}, pose: [0.863, 0.653]}
  - {shape: {box: [0.100, 0.521, 0.300]}, pose: [0.863, -0.653]}
  - {shape: {box: [1.826, 0.100, 0.300]}, pose: [-0.000, 0.863]}
  - {shape: {box: [0.100, 1.826, 0.300]}, pose: [-0.863, -0.000]}
  - {shape: {box: [0.521, 0.100, 0.300]}, pose: [0.653, -0.863]}
  - {shape: {box: [0.521, 0.100, 0.300]}, pose: [-0.653, -0.863]}
  - {shape: {box: [0.100, 2.020, 0.300]}, pose: [0.442, -1.823]}
  - {shape: {box: [0.100, 2.020, 0.300]}, pose: [-0.442, -1.823]}
  - {shape: {box: [0.984, 0.100, 0.300]}, pose: [-0.000, -2.883]}
