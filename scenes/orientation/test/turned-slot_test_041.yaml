# turned-slot_test_041: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000046: agent_radius=0.170 bar=0.973x0.219 aspect=4.443 slot=0.277x0.777 yaw=-0.993 room=3.466
# feasible by reference: reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 16593451 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.140 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 56.895 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 16593451 nodes expanded)
name: turned-slot_test_041
bounds: [-1.883, -1.883, 1.883, 2.660]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [1.358, 0.393]
object: {name: bar, shape: {box: [0.973, 0.219, 0.100]}, start: [0.065, -0.669, 0.993], mass: 0.3}
goal: {center: [-0.418, 1.923], size: [0.277, 0.100]}
obstacles:
  - {shape: {box: [3.666, 0.100, 0.300]}, pose: [-0.000, -1.783]}
  - {shape: {box: [0.100, 3.466, 0.300]}, pose: [1.783, 0.000]}
  - {shape: {box: [0.100, 3.466, 0.300]}, pose: [-1.783, 0.000]}
  - {shape: {box: [2.113, 0.877, 0.300]}, pose: [0.777, 2.172]}
  - {shape: {box: [1.277, 0.877, 0.300]}, pose: [-1.195, 2.172]}
  - {shape: {box: [0.277, 0.100, 0.300]}, pose: [-0.418, 2.560]}
