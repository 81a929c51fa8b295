# piano_test2_001: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000001: agent_radius=0.240 kind=room bar=1.162x0.178 aspect=6.528 corridor=0.780 room=1.588
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.731 m past it), where a bar at its start yaw (along x, 1.162 m long) overlaps the walls of the 0.780 m leg: no placement unturned is in the goal
name: piano_test2_001_2dof
bounds: [-3.252, -2.749, 0.944, 0.944]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.782, -0.000]
object: {name: bar, shape: {box: [1.162, 0.178, 0.100]}, start: [-1.791, -0.281], mass: 0.3}
goal: {center: [0.000, -1.675], size: [0.760, 0.300]}
obstacles:
  - {shape: {box: [2.408, 0.100, 0.300]}, pose: [-1.998, 0.440]}
  - {shape: {box: [2.408, 0.100, 0.300]}, pose: [-1.998, -0.440]}
  - {shape: {box: [0.100, 0.780, 0.300]}, pose: [-3.152, -0.000]}
  - {shape: {box: [0.100, 0.504, 0.300]}, pose: [-0.844, 0.642]}
  - {shape: {box: [0.100, 0.504, 0.300]}, pose: [-0.844, -0.642]}
  - {shape: {box: [1.788, 0.100, 0.300]}, pose: [0.000, 0.844]}
  - {shape: {box: [0.100, 1.788, 0.300]}, pose: [0.844, -0.000]}
  - {shape: {box: [0.504, 0.100, 0.300]}, pose: [-0.642, -0.844]}
  - {shape: {box: [0.504, 0.100, 0.300]}, pose: [0.642, -0.844]}
  - {shape: {box: [0.100, 1.805, 0.300]}, pose: [-0.440, -1.697]}
  - {shape: {box: [0.100, 1.805, 0.300]}, pose: [0.440, -1.697]}
  - {shape: {box: [0.980, 0.100, 0.300]}, pose: [0.000, -2.649]}
