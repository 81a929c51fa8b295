# piano_test_039: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000045: agent_radius=0.100 kind=room bar=1.151x0.214 aspect=5.379 corridor=0.509 room=1.458
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.726 m past it), where a bar at its start yaw (along x, 1.151 m long) overlaps the walls of the 0.509 m leg: no placement unturned is in the goal
name: piano_test_039_2dof
bounds: [-3.208, -0.879, 0.879, 2.686]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.878, 0.000]
object: {name: bar, shape: {box: [1.151, 0.214, 0.100]}, start: [-2.033, 0.128], mass: 0.3}
goal: {center: [0.000, 1.605], size: [0.489, 0.300]}
obstacles:
  - {shape: {box: [2.429, 0.100, 0.300]}, pose: [-1.944, -0.305]}
  - {shape: {box: [2.429, 0.100, 0.300]}, pose: [-1.944, 0.305]}
  - {shape: {box: [0.100, 0.509, 0.300]}, pose: [-3.108, 0.000]}
  - {shape: {box: [0.100, 0.575, 0.300]}, pose: [-0.779, -0.542]}
  - {shape: {box: [0.100, 0.575, 0.300]}, pose: [-0.779, 0.542]}
  - {shape: {box: [1.658, 0.100, 0.300]}, pose: [0.000, -0.779]}
  - {shape: {box: [0.100, 1.658, 0.300]}, pose: [0.779, 0.000]}
  - {shape: {box: [0.575, 0.100, 0.300]}, pose: [-0.542, 0.779]}
  - {shape: {box: [0.575, 0.100, 0.300]}, pose: [0.542, 0.779]}
  - {shape: {box: [0.100, 1.807, 0.300]}, pose: [-0.305, 1.633]}
  - {shape: {box: [0.100, 1.807, 0.300]}, pose: [0.305, 1.633]}
  - {shape: {box: [0.709, 0.100, 0.300]}, pose: [0.000, 2.586]}
