# turned-slot_test_070: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000076: agent_radius=0.190 bar=0.949x0.132 aspect=7.189 slot=0.176x0.721 yaw=0.104 room=3.244
# feasible by reference: reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 14268658 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 5.959 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 14268658 nodes expanded)
name: turned-slot_test_070
bounds: [-1.772, -1.772, 1.772, 2.493]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.953, 0.195]
object: {name: bar, shape: {box: [0.949, 0.132, 0.100]}, start: [0.025, -0.589, 0.104], mass: 0.3}
goal: {center: [-0.389, 1.768], size: [0.176, 0.100]}
obstacles:
  - {shape: {box: [3.444, 0.100, 0.300]}, pose: [0.000, -1.672]}
  - {shape: {box: [0.100, 3.244, 0.300]}, pose: [-1.672, 0.000]}
  - {shape: {box: [0.100, 3.244, 0.300]}, pose: [1.672, 0.000]}
  - {shape: {box: [1.245, 0.821, 0.300]}, pose: [-1.100, 2.033]}
  - {shape: {box: [2.023, 0.821, 0.300]}, pose: [0.711, 2.033]}
  - {shape: {box: [0.176, 0.100, 0.300]}, pose: [-0.389, 2.393]}
