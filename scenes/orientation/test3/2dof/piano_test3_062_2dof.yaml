# piano_test3_062: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000069: agent_radius=0.180 kind=bend bar=0.716x0.087 aspect=8.230 corridor=0.552 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.508 m past it), where a bar at its start yaw (along x, 0.716 m long) overlaps the walls of the 0.552 m leg: no placement unturned is in the goal
name: piano_test3_062_2dof
bounds: [-0.426, -1.765, 2.480, 0.426]
robot: robots/disc_agent_r180.urdf
agent_start: [2.070, -0.000]
object: {name: bar, shape: {box: [0.716, 0.087, 0.100]}, start: [1.362, 0.213], mass: 0.3}
goal: {center: [-0.000, -0.934], size: [0.532, 0.300]}
obstacles:
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [1.353, 0.326]}
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [1.353, -0.326]}
  - {shape: {box: [0.100, 0.552, 0.300]}, pose: [2.380, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, 0.326]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, -0.326]}
  - {shape: {box: [0.752, 0.100, 0.300]}, pose: [-0.000, 0.326]}
  - {shape: {box: [0.100, 0.752, 0.300]}, pose: [-0.326, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.326, -0.326]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.326, -0.326]}
  - {shape: {box: [0.100, 1.339, 0.300]}, pose: [0.326, -0.946]}
  - {shape: {box: [0.100, 1.339, 0.300]}, pose: [-0.326, -0.946]}
  - {shape: {box: [0.752, 0.100, 0.300]}, pose: [-0.000, -1.665]}
