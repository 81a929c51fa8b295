# piano_test_040: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000046: agent_radius=0.100 kind=room bar=0.692x0.086 aspect=8.047 corridor=0.379 room=0.906
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.496 m past it), where a bar at its start yaw (along x, 0.692 m long) overlaps the walls of the 0.379 m leg: no placement unturned is in the goal
name: piano_test_040_2dof
bounds: [-0.603, -2.155, 2.427, 0.603]
robot: robots/disc_agent_r100.urdf
agent_start: [2.097, -0.000]
object: {name: bar, shape: {box: [0.692, 0.086, 0.100]}, start: [1.481, -0.127], mass: 0.3}
goal: {center: [-0.000, -1.099], size: [0.359, 0.300]}
obstacles:
  - {shape: {box: [1.924, 0.100, 0.300]}, pose: [1.415, 0.240]}
  - {shape: {box: [1.924, 0.100, 0.300]}, pose: [1.415, -0.240]}
  - {shape: {box: [0.100, 0.379, 0.300]}, pose: [2.327, -0.000]}
  - {shape: {box: [0.100, 0.364, 0.300]}, pose: [0.503, 0.371]}
  - {shape: {box: [0.100, 0.364, 0.300]}, pose: [0.503, -0.371]}
  - {shape: {box: [1.106, 0.100, 0.300]}, pose: [-0.000, 0.503]}
  - {shape: {box: [0.100, 1.106, 0.300]}, pose: [-0.503, -0.000]}
  - {shape: {box: [0.364, 0.100, 0.300]}, pose: [0.371, -0.503]}
  - {shape: {box: [0.364, 0.100, 0.300]}, pose: [-0.371, -0.503]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [0.240, -1.229]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [-0.240, -1.229]}
  - {shape: {box: [0.579, 0.100, 0.300]}, pose: [-0.000, -2.055]}
