# turned-slot_test3_019: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000019: agent_radius=0.240 bar=1.022x0.114 aspect=8.965 slot=0.150x0.748 yaw=-0.700 room=3.302
# feasible by reference: reference: a way with grasp end+, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 11937256 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 40.107 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 11937256 nodes expanded)
name: turned-slot_test3_019
bounds: [-1.801, -2.549, 1.801, 1.801]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.720, 1.089]
object: {name: bar, shape: {box: [1.022, 0.114, 0.100]}, start: [0.238, 1.032, -0.700], mass: 0.3}
goal: {center: [-0.327, -1.788], size: [0.150, 0.100]}
obstacles:
  - {shape: {box: [3.502, 0.100, 0.300]}, pose: [-0.000, 1.701]}
  - {shape: {box: [0.100, 3.302, 0.300]}, pose: [1.701, -0.000]}
  - {shape: {box: [0.100, 3.302, 0.300]}, pose: [-1.701, -0.000]}
  - {shape: {box: [2.003, 0.848, 0.300]}, pose: [0.750, -2.075]}
  - {shape: {box: [1.349, 0.848, 0.300]}, pose: [-1.077, -2.075]}
  - {shape: {box: [0.150, 0.100, 0.300]}, pose: [-0.327, -2.449]}
