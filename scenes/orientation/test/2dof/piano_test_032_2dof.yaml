# piano_test_032: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000037: agent_radius=0.240 kind=room bar=0.912x0.160 aspect=5.700 corridor=0.786 room=1.414
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.606 m past it), where a bar at its start yaw (along x, 0.912 m long) overlaps the walls of the 0.786 m leg: no placement unturned is in the goal
name: piano_test_032_2dof
bounds: [-3.043, -2.676, 0.857, 0.857]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.573, -0.000]
object: {name: bar, shape: {box: [0.912, 0.160, 0.100]}, start: [-1.707, -0.293], mass: 0.3}
goal: {center: [0.000, -1.463], size: [0.766, 0.300]}
obstacles:
  - {shape: {box: [2.286, 0.100, 0.300]}, pose: [-1.850, 0.443]}
  - {shape: {box: [2.286, 0.100, 0.300]}, pose: [-1.850, -0.443]}
  - {shape: {box: [0.100, 0.786, 0.300]}, pose: [-2.943, -0.000]}
  - {shape: {box: [0.100, 0.414, 0.300]}, pose: [-0.757, 0.600]}
  - {shape: {box: [0.100, 0.414, 0.300]}, pose: [-0.757, -0.600]}
  - {shape: {box: [1.614, 0.100, 0.300]}, pose: [0.000, 0.757]}
  - {shape: {box: [0.100, 1.614, 0.300]}, pose: [0.757, -0.000]}
  - {shape: {box: [0.414, 0.100, 0.300]}, pose: [-0.600, -0.757]}
  - {shape: {box: [0.414, 0.100, 0.300]}, pose: [0.600, -0.757]}
  - {shape: {box: [0.100, 1.819, 0.300]}, pose: [-0.443, -1.616]}
  - {shape: {box: [0.100, 1.819, 0.300]}, pose: [0.443, -1.616]}
  - {shape: {box: [0.986, 0.100, 0.300]}, pose: [0.000, -2.576]}
