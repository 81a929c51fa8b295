# piano_test_009: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000010: agent_radius=0.140 kind=room bar=1.134x0.162 aspect=7.000 corridor=0.529 room=1.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.717 m past it), where a bar at its start yaw (along x, 1.134 m long) overlaps the walls of the 0.529 m leg: no placement unturned is in the goal
name: piano_test_009_2dof
bounds: [-3.056, -2.960, 0.933, 0.933]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.686, -0.000]
object: {name: bar, shape: {box: [1.134, 0.162, 0.100]}, start: [-1.809, -0.164], mass: 0.3}
goal: {center: [0.000, -1.650], size: [0.509, 0.300]}
obstacles:
  - {shape: {box: [2.223, 0.100, 0.300]}, pose: [-1.895, 0.315]}
  - {shape: {box: [2.223, 0.100, 0.300]}, pose: [-1.895, -0.315]}
  - {shape: {box: [0.100, 0.529, 0.300]}, pose: [-2.956, -0.000]}
  - {shape: {box: [0.100, 0.619, 0.300]}, pose: [-0.833, 0.574]}
  - {shape: {box: [0.100, 0.619, 0.300]}, pose: [-0.833, -0.574]}
  - {shape: {box: [1.766, 0.100, 0.300]}, pose: [0.000, 0.833]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [0.833, -0.000]}
  - {shape: {box: [0.619, 0.100, 0.300]}, pose: [-0.574, -0.833]}
  - {shape: {box: [0.619, 0.100, 0.300]}, pose: [0.574, -0.833]}
  - {shape: {box: [0.100, 2.027, 0.300]}, pose: [-0.315, -1.797]}
  - {shape: {box: [0.100, 2.027, 0.300]}, pose: [0.315, -1.797]}
  - {shape: {box: [0.729, 0.100, 0.300]}, pose: [0.000, -2.860]}
