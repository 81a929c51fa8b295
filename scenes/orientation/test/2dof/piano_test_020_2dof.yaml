# piano_test_020: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000023: agent_radius=0.220 kind=bend bar=0.874x0.100 aspect=8.740 corridor=0.668 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.587 m past it), where a bar at its start yaw (along x, 0.874 m long) overlaps the walls of the 0.668 m leg: no placement unturned is in the goal
name: piano_test_020_2dof
bounds: [-2.745, -0.484, 0.484, 2.339]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.295, 0.000]
object: {name: bar, shape: {box: [0.874, 0.100, 0.100]}, start: [-1.468, -0.264], mass: 0.3}
goal: {center: [0.000, 1.071], size: [0.648, 0.300]}
obstacles:
  - {shape: {box: [2.361, 0.100, 0.300]}, pose: [-1.515, -0.384]}
  - {shape: {box: [2.361, 0.100, 0.300]}, pose: [-1.515, 0.384]}
  - {shape: {box: [0.100, 0.668, 0.300]}, pose: [-2.645, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.384, -0.384]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.384, 0.384]}
  - {shape: {box: [0.868, 0.100, 0.300]}, pose: [0.000, -0.384]}
  - {shape: {box: [0.100, 0.868, 0.300]}, pose: [0.384, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.384, 0.384]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.384, 0.384]}
  - {shape: {box: [0.100, 1.855, 0.300]}, pose: [-0.384, 1.262]}
  - {shape: {box: [0.100, 1.855, 0.300]}, pose: [0.384, 1.262]}
  - {shape: {box: [0.868, 0.100, 0.300]}, pose: [0.000, 2.239]}
