# piano_test_018: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000021: agent_radius=0.170 kind=bend bar=0.635x0.068 aspect=9.338 corridor=0.499 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.467 m past it), where a bar at its start yaw (along x, 0.635 m long) overlaps the walls of the 0.499 m leg: no placement unturned is in the goal
name: piano_test_018_2dof
bounds: [-2.089, -1.920, 0.400, 0.400]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.690, -0.000]
object: {name: bar, shape: {box: [0.635, 0.068, 0.100]}, start: [-1.032, 0.196], mass: 0.3}
goal: {center: [0.000, -0.867], size: [0.479, 0.300]}
obstacles:
  - {shape: {box: [1.790, 0.100, 0.300]}, pose: [-1.144, 0.300]}
  - {shape: {box: [1.790, 0.100, 0.300]}, pose: [-1.144, -0.300]}
  - {shape: {box: [0.100, 0.499, 0.300]}, pose: [-1.990, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.300, 0.300]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.300, -0.300]}
  - {shape: {box: [0.699, 0.100, 0.300]}, pose: [0.000, 0.300]}
  - {shape: {box: [0.100, 0.699, 0.300]}, pose: [0.300, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.300, -0.300]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.300, -0.300]}
  - {shape: {box: [0.100, 1.520, 0.300]}, pose: [-0.300, -1.010]}
  - {shape: {box: [0.100, 1.520, 0.300]}, pose: [0.300, -1.010]}
  - {shape: {box: [0.699, 0.100, 0.300]}, pose: [0.000, -1.820]}
