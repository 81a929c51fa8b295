# turned-slot_test_005: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000005: agent_radius=0.210 bar=1.117x0.153 aspect=7.301 slot=0.207x0.816 yaw=-0.898 room=3.986
# feasible by reference: reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 21647508 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.107 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 51.452 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 21647508 nodes expanded)
name: turned-slot_test_005
bounds: [-2.143, -2.143, 2.143, 2.959]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.086, -0.180]
object: {name: bar, shape: {box: [1.117, 0.153, 0.100]}, start: [-0.233, -0.512, 0.898], mass: 0.3}
goal: {center: [0.248, 2.150], size: [0.207, 0.100]}
obstacles:
  - {shape: {box: [4.186, 0.100, 0.300]}, pose: [-0.000, -2.043]}
  - {shape: {box: [0.100, 3.986, 0.300]}, pose: [2.043, 0.000]}
  - {shape: {box: [0.100, 3.986, 0.300]}, pose: [-2.043, 0.000]}
  - {shape: {box: [1.742, 0.916, 0.300]}, pose: [1.222, 2.451]}
  - {shape: {box: [2.238, 0.916, 0.300]}, pose: [-0.974, 2.451]}
  - {shape: {box: [0.207, 0.100, 0.300]}, pose: [0.248, 2.859]}
