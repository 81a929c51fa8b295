# piano_test_052: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000059: agent_radius=0.190 kind=room bar=0.745x0.130 aspect=5.731 corridor=0.610 room=1.142
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.523 m past it), where a bar at its start yaw (along x, 0.745 m long) overlaps the walls of the 0.610 m leg: no placement unturned is in the goal
name: piano_test_052_2dof
bounds: [-0.721, -0.721, 2.432, 2.242]
robot: robots/disc_agent_r190.urdf
agent_start: [2.012, 0.000]
object: {name: bar, shape: {box: [0.745, 0.130, 0.100]}, start: [1.280, 0.220], mass: 0.3}
goal: {center: [-0.000, 1.244], size: [0.590, 0.300]}
obstacles:
  - {shape: {box: [1.811, 0.100, 0.300]}, pose: [1.477, -0.355]}
  - {shape: {box: [1.811, 0.100, 0.300]}, pose: [1.477, 0.355]}
  - {shape: {box: [0.100, 0.610, 0.300]}, pose: [2.332, 0.000]}
  - {shape: {box: [0.100, 0.366, 0.300]}, pose: [0.621, -0.488]}
  - {shape: {box: [0.100, 0.366, 0.300]}, pose: [0.621, 0.488]}
  - {shape: {box: [1.342, 0.100, 0.300]}, pose: [-0.000, -0.621]}
  - {shape: {box: [0.100, 1.342, 0.300]}, pose: [-0.621, 0.000]}
  - {shape: {box: [0.366, 0.100, 0.300]}, pose: [0.488, 0.621]}
  - {shape: {box: [0.366, 0.100, 0.300]}, pose: [-0.488, 0.621]}
  - {shape: {box: [0.100, 1.521, 0.300]}, pose: [0.355, 1.331]}
  - {shape: {box: [0.100, 1.521, 0.300]}, pose: [-0.355, 1.331]}
  - {shape: {box: [0.810, 0.100, 0.300]}, pose: [-0.000, 2.142]}
