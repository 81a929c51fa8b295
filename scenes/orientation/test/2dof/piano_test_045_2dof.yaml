# piano_test_045: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000051: agent_radius=0.100 kind=room bar=1.168x0.220 aspect=5.309 corridor=0.506 room=1.526
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.734 m past it), where a bar at its start yaw (along x, 1.168 m long) overlaps the walls of the 0.506 m leg: no placement unturned is in the goal
name: piano_test_045_2dof
bounds: [-0.913, -2.810, 2.957, 0.913]
robot: robots/disc_agent_r100.urdf
agent_start: [2.627, -0.000]
object: {name: bar, shape: {box: [1.168, 0.220, 0.100]}, start: [1.773, 0.123], mass: 0.3}
goal: {center: [-0.000, -1.647], size: [0.486, 0.300]}
obstacles:
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [1.835, 0.303]}
  - {shape: {box: [2.144, 0.100, 0.300]}, pose: [1.835, -0.303]}
  - {shape: {box: [0.100, 0.506, 0.300]}, pose: [2.857, -0.000]}
  - {shape: {box: [0.100, 0.610, 0.300]}, pose: [0.813, 0.558]}
  - {shape: {box: [0.100, 0.610, 0.300]}, pose: [0.813, -0.558]}
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [-0.000, 0.813]}
  - {shape: {box: [0.100, 1.726, 0.300]}, pose: [-0.813, -0.000]}
  - {shape: {box: [0.610, 0.100, 0.300]}, pose: [0.558, -0.813]}
  - {shape: {box: [0.610, 0.100, 0.300]}, pose: [-0.558, -0.813]}
  - {shape: {box: [0.100, 1.897, 0.300]}, pose: [0.303, -1.712]}
  - {shape: {box: [0.100, 1.897, 0.300]}, pose: [-0.303, -1.712]}
  - {shape: {box: [0.706, 0.100, 0.300]}, pose: [-0.000, -2.710]}
