# piano_test3_025: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000028: agent_radius=0.220 kind=bend bar=1.196x0.132 aspect=9.061 corridor=0.720 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.748 m past it), where a bar at its start yaw (along x, 1.196 m long) overlaps the walls of the 0.720 m leg: no placement unturned is in the goal
name: piano_test3_025_2dof
bounds: [-2.985, -2.534, 0.510, 0.510]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.535, -0.000]
object: {name: bar, shape: {box: [1.196, 0.132, 0.100]}, start: [-1.547, 0.274], mass: 0.3}
goal: {center: [0.000, -1.258], size: [0.700, 0.300]}
obstacles:
  - {shape: {box: [2.575, 0.100, 0.300]}, pose: [-1.648, 0.410]}
  - {shape: {box: [2.575, 0.100, 0.300]}, pose: [-1.648, -0.410]}
  - {shape: {box: [0.100, 0.720, 0.300]}, pose: [-2.885, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, 0.410]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, -0.410]}
  - {shape: {box: [0.920, 0.100, 0.300]}, pose: [0.000, 0.410]}
  - {shape: {box: [0.100, 0.920, 0.300]}, pose: [0.410, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.410, -0.410]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.410, -0.410]}
  - {shape: {box: [0.100, 2.024, 0.300]}, pose: [-0.410, -1.372]}
  - {shape: {box: [0.100, 2.024, 0.300]}, pose: [0.410, -1.372]}
  - {shape: {box: [0.920, 0.100, 0.300]}, pose: [0.000, -2.434]}
