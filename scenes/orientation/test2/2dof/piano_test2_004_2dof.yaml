# piano_test2_004: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000004: agent_radius=0.220 kind=bend bar=1.022x0.148 aspect=6.905 corridor=0.714 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.661 m past it), where a bar at its start yaw (along x, 1.022 m long) overlaps the walls of the 0.714 m leg: no placement unturned is in the goal
name: piano_test2_004_2dof
bounds: [-0.507, -0.507, 2.641, 2.421]
robot: robots/disc_agent_r220.urdf
agent_start: [2.191, 0.000]
object: {name: bar, shape: {box: [1.022, 0.148, 0.100]}, start: [1.290, -0.263], mass: 0.3}
goal: {center: [-0.000, 1.168], size: [0.694, 0.300]}
obstacles:
  - {shape: {box: [2.234, 0.100, 0.300]}, pose: [1.474, -0.407]}
  - {shape: {box: [2.234, 0.100, 0.300]}, pose: [1.474, 0.407]}
  - {shape: {box: [0.100, 0.714, 0.300]}, pose: [2.541, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.407, -0.407]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.407, 0.407]}
  - {shape: {box: [0.914, 0.100, 0.300]}, pose: [-0.000, -0.407]}
  - {shape: {box: [0.100, 0.914, 0.300]}, pose: [-0.407, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.407, 0.407]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.407, 0.407]}
  - {shape: {box: [0.100, 1.914, 0.300]}, pose: [0.407, 1.314]}
  - {shape: {box: [0.100, 1.914, 0.300]}, pose: [-0.407, 1.314]}
  - {shape: {box: [0.914, 0.100, 0.300]}, pose: [-0.000, 2.321]}
