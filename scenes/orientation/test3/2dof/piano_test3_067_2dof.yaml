# piano_test3_067: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000074: agent_radius=0.220 kind=bend bar=1.069x0.169 aspect=6.325 corridor=0.734 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.685 m past it), where a bar at its start yaw (along x, 1.069 m long) overlaps the walls of the 0.734 m leg: no placement unturned is in the goal
name: piano_test3_067_2dof
bounds: [-0.517, -0.517, 3.005, 2.206]
robot: robots/disc_agent_r220.urdf
agent_start: [2.555, 0.000]
object: {name: bar, shape: {box: [1.069, 0.169, 0.100]}, start: [1.631, 0.262], mass: 0.3}
goal: {center: [-0.000, 1.202], size: [0.714, 0.300]}
obstacles:
  - {shape: {box: [2.588, 0.100, 0.300]}, pose: [1.661, -0.417]}
  - {shape: {box: [2.588, 0.100, 0.300]}, pose: [1.661, 0.417]}
  - {shape: {box: [0.100, 0.734, 0.300]}, pose: [2.905, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, -0.417]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, 0.417]}
  - {shape: {box: [0.934, 0.100, 0.300]}, pose: [-0.000, -0.417]}
  - {shape: {box: [0.100, 0.934, 0.300]}, pose: [-0.417, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.417, 0.417]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.417, 0.417]}
  - {shape: {box: [0.100, 1.689, 0.300]}, pose: [0.417, 1.212]}
  - {shape: {box: [0.100, 1.689, 0.300]}, pose: [-0.417, 1.212]}
  - {shape: {box: [0.934, 0.100, 0.300]}, pose: [-0.000, 2.106]}
