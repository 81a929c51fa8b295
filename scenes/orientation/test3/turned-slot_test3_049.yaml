# turned-slot_test3_049: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000052: agent_radius=0.190 bar=0.669x0.122 aspect=5.484 slot=0.168x0.576 yaw=-0.585 room=2.620
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 8799107 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 33.518 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 8799107 nodes expanded)
name: turned-slot_test3_049
bounds: [-1.460, -1.460, 1.460, 2.036]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.404, 0.852]
object: {name: bar, shape: {box: [0.669, 0.122, 0.100]}, start: [-0.723, 0.247, 0.585], mass: 0.3}
goal: {center: [-0.087, 1.451], size: [0.168, 0.100]}
obstacles:
  - {shape: {box: [2.820, 0.100, 0.300]}, pose: [-0.000, -1.360]}
  - {shape: {box: [0.100, 2.620, 0.300]}, pose: [1.360, 0.000]}
  - {shape: {box: [0.100, 2.620, 0.300]}, pose: [-1.360, 0.000]}
  - {shape: {box: [1.413, 0.676, 0.300]}, pose: [0.704, 1.648]}
  - {shape: {box: [1.239, 0.676, 0.300]}, pose: [-0.791, 1.648]}
  - {shape: {box: [0.168, 0.100, 0.300]}, pose: [-0.087, 1.936]}
