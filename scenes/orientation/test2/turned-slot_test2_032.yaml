# turned-slot_test2_032: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000037: agent_radius=0.230 bar=1.090x0.231 aspect=4.719 slot=0.291x0.841 yaw=0.460 room=3.844
# feasible by reference: reference: a way with grasp end+, 46 yaw step(s) of 2.5 deg (grid 0.020 m, 13664225 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.146 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.060 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 26.356 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 46 yaw step(s) of 2.5 deg (grid 0.020 m, 13664225 nodes expanded)
name: turned-slot_test2_032
bounds: [-2.072, -2.913, 2.072, 2.072]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [1.243, 1.067]
object: {name: bar, shape: {box: [1.090, 0.231, 0.100]}, start: [-1.018, 1.410, -0.460], mass: 0.3}
goal: {center: [-0.467, -2.118], size: [0.291, 0.100]}
obstacles:
  - {shape: {box: [4.044, 0.100, 0.300]}, pose: [0.000, 1.972]}
  - {shape: {box: [0.100, 3.844, 0.300]}, pose: [-1.972, -0.000]}
  - {shape: {box: [0.100, 3.844, 0.300]}, pose: [1.972, -0.000]}
  - {shape: {box: [1.409, 0.941, 0.300]}, pose: [-1.317, -2.393]}
  - {shape: {box: [2.343, 0.941, 0.300]}, pose: [0.850, -2.393]}
  - {shape: {box: [0.291, 0.100, 0.300]}, pose: [-0.467, -2.813]}
