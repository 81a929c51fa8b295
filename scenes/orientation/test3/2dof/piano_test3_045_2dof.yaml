# piano_test3_045: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000049: agent_radius=0.220 kind=bend bar=0.928x0.143 aspect=6.490 corridor=0.739 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.614 m past it), where a bar at its start yaw (along x, 0.928 m long) overlaps the walls of the 0.739 m leg: no placement unturned is in the goal
name: piano_test3_045_2dof
bounds: [-0.520, -2.390, 2.879, 0.520]
robot: robots/disc_agent_r220.urdf
agent_start: [2.429, -0.000]
object: {name: bar, shape: {box: [0.928, 0.143, 0.100]}, start: [1.576, 0.278], mass: 0.3}
goal: {center: [-0.000, -1.134], size: [0.719, 0.300]}
obstacles:
  - {shape: {box: [2.460, 0.100, 0.300]}, pose: [1.600, 0.420]}
  - {shape: {box: [2.460, 0.100, 0.300]}, pose: [1.600, -0.420]}
  - {shape: {box: [0.100, 0.739, 0.300]}, pose: [2.779, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.420, 0.420]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.420, -0.420]}
  - {shape: {box: [0.939, 0.100, 0.300]}, pose: [-0.000, 0.420]}
  - {shape: {box: [0.100, 0.939, 0.300]}, pose: [-0.420, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.420, -0.420]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.420, -0.420]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [0.420, -1.305]}
  - {shape: {box: [0.100, 1.870, 0.300]}, pose: [-0.420, -1.305]}
  - {shape: {box: [0.939, 0.100, 0.300]}, pose: [-0.000, -2.290]}
