# turned-slot_test3_040: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000043: agent_radius=0.210 bar=0.962x0.132 aspect=7.288 slot=0.176x0.727 yaw=0.674 room=3.124
# feasible by reference: reference: a way with grasp end+, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 11863248 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 38.617 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 11863248 nodes expanded)
name: turned-slot_test3_040
bounds: [-1.712, -1.712, 1.712, 2.439]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.076, -0.214]
object: {name: bar, shape: {box: [0.962, 0.132, 0.100]}, start: [0.318, 0.663, 0.674], mass: 0.3}
goal: {center: [0.746, 1.708], size: [0.176, 0.100]}
obstacles:
  - {shape: {box: [3.324, 0.100, 0.300]}, pose: [0.000, -1.612]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [-1.612, 0.000]}
  - {shape: {box: [0.100, 3.124, 0.300]}, pose: [1.612, 0.000]}
  - {shape: {box: [2.320, 0.827, 0.300]}, pose: [-0.502, 1.976]}
  - {shape: {box: [0.828, 0.827, 0.300]}, pose: [1.248, 1.976]}
  - {shape: {box: [0.176, 0.100, 0.300]}, pose: [0.746, 2.339]}
