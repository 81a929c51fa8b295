# piano_test_037: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000042: agent_radius=0.150 kind=room bar=1.085x0.247 aspect=4.393 corridor=0.677 room=1.526
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.693 m past it), where a bar at its start yaw (along x, 1.085 m long) overlaps the walls of the 0.677 m leg: no placement unturned is in the goal
name: piano_test_037_2dof
bounds: [-0.913, -0.913, 3.020, 2.624]
robot: robots/disc_agent_r150.urdf
agent_start: [2.640, 0.000]
object: {name: bar, shape: {box: [1.085, 0.247, 0.100]}, start: [1.778, 0.195], mass: 0.3}
goal: {center: [-0.000, 1.606], size: [0.657, 0.300]}
obstacles:
  - {shape: {box: [2.207, 0.100, 0.300]}, pose: [1.867, -0.389]}
  - {shape: {box: [2.207, 0.100, 0.300]}, pose: [1.867, 0.389]}
  - {shape: {box: [0.100, 0.677, 0.300]}, pose: [2.920, 0.000]}
  - {shape: {box: [0.100, 0.525, 0.300]}, pose: [0.813, -0.601]}
  - {shape: {box: [0.100, 0.525, 0.300]}, pose: [0.813, 0.601]}
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [-0.000, -0.813]}
  - {shape: {box: [0.100, 1.726, 0.300]}, pose: [-0.813, 0.000]}
  - {shape: {box: [0.525, 0.100, 0.300]}, pose: [0.601, 0.813]}
  - {shape: {box: [0.525, 0.100, 0.300]}, pose: [-0.601, 0.813]}
  - {shape: {box: [0.100, 1.711, 0.300]}, pose: [0.389, 1.619]}
  - {shape: {box: [0.100, 1.711, 0.300]}, pose: [-0.389, 1.619]}
  - {shape: {box: [0.877, 0.100, 0.300]}, pose: [-0.000, 2.524]}
