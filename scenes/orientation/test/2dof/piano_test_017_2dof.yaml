# piano_test_017: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000020: agent_radius=0.170 kind=room bar=0.674x0.072 aspect=9.361 corridor=0.499 room=0.976
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.487 m past it), where a bar at its start yaw (along x, 0.674 m long) overlaps the walls of the 0.499 m leg: no placement unturned is in the goal
name: piano_test_017_2dof
bounds: [-2.567, -1.980, 0.638, 0.638]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.167, -0.000]
object: {name: bar, shape: {box: [0.674, 0.072, 0.100]}, start: [-1.490, -0.194], mass: 0.3}
goal: {center: [0.000, -1.125], size: [0.479, 0.300]}
obstacles:
  - {shape: {box: [2.029, 0.100, 0.300]}, pose: [-1.503, 0.300]}
  - {shape: {box: [2.029, 0.100, 0.300]}, pose: [-1.503, -0.300]}
  - {shape: {box: [0.100, 0.499, 0.300]}, pose: [-2.467, -0.000]}
  - {shape: {box: [0.100, 0.338, 0.300]}, pose: [-0.538, 0.419]}
  - {shape: {box: [0.100, 0.338, 0.300]}, pose: [-0.538, -0.419]}
  - {shape: {box: [1.176, 0.100, 0.300]}, pose: [0.000, 0.538]}
  - {shape: {box: [0.100, 1.176, 0.300]}, pose: [0.538, -0.000]}
  - {shape: {box: [0.338, 0.100, 0.300]}, pose: [-0.419, -0.538]}
  - {shape: {box: [0.338, 0.100, 0.300]}, pose: [0.419, -0.538]}
  - {shape: {box: [0.100, 1.342, 0.300]}, pose: [-0.300, -1.159]}
  - {shape: {box: [0.100, 1.342, 0.300]}, pose: [0.300, -1.159]}
  - {shape: {box: [0.699, 0.100, 0.300]}, pose: [0.000, -1.880]}
