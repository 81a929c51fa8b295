# piano_test_043: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000049: agent_radius=0.240 kind=bend bar=1.197x0.189 aspect=6.333 corridor=0.802 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.749 m past it), where a bar at its start yaw (along x, 1.197 m long) overlaps the walls of the 0.802 m leg: no placement unturned is in the goal
name: piano_test_043_2dof
bounds: [-3.157, -2.360, 0.551, 0.551]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.687, -0.000]
object: {name: bar, shape: {box: [1.197, 0.189, 0.100]}, start: [-1.678, 0.287], mass: 0.3}
goal: {center: [0.000, -1.300], size: [0.782, 0.300]}
obstacles:
  - {shape: {box: [2.706, 0.100, 0.300]}, pose: [-1.754, 0.451]}
  - {shape: {box: [2.706, 0.100, 0.300]}, pose: [-1.754, -0.451]}
  - {shape: {box: [0.100, 0.802, 0.300]}, pose: [-3.057, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.451, 0.451]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.451, -0.451]}
  - {shape: {box: [1.002, 0.100, 0.300]}, pose: [0.000, 0.451]}
  - {shape: {box: [0.100, 1.002, 0.300]}, pose: [0.451, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.451, -0.451]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.451, -0.451]}
  - {shape: {box: [0.100, 1.809, 0.300]}, pose: [-0.451, -1.305]}
  - {shape: {box: [0.100, 1.809, 0.300]}, pose: [0.451, -1.305]}
  - {shape: {box: [1.002, 0.100, 0.300]}, pose: [0.000, -2.260]}
