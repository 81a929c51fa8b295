# piano_test3_064: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000071: agent_radius=0.140 kind=room bar=1.169x0.232 aspect=5.039 corridor=0.641 room=1.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.735 m past it), where a bar at its start yaw (along x, 1.169 m long) overlaps the walls of the 0.641 m leg: no placement unturned is in the goal
name: piano_test3_064_2dof
bounds: [-3.295, -3.094, 0.933, 0.933]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.925, -0.000]
object: {name: bar, shape: {box: [1.169, 0.232, 0.100]}, start: [-2.031, 0.185], mass: 0.3}
goal: {center: [0.000, -1.668], size: [0.621, 0.300]}
obstacles:
  - {shape: {box: [2.462, 0.100, 0.300]}, pose: [-2.014, 0.371]}
  - {shape: {box: [2.462, 0.100, 0.300]}, pose: [-2.014, -0.371]}
  - {shape: {box: [0.100, 0.641, 0.300]}, pose: [-3.195, -0.000]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.833, 0.602]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.833, -0.602]}
  - {shape: {box: [1.766, 0.100, 0.300]}, pose: [0.000, 0.833]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [0.833, -0.000]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [-0.602, -0.833]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [0.602, -0.833]}
  - {shape: {box: [0.100, 2.161, 0.300]}, pose: [-0.371, -1.864]}
  - {shape: {box: [0.100, 2.161, 0.300]}, pose: [0.371, -1.864]}
  - {shape: {box: [0.841, 0.100, 0.300]}, pose: [0.000, -2.994]}
