# turned-slot_test2_003: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000003: agent_radius=0.160 bar=0.996x0.162 aspect=6.148 slot=0.192x0.759 yaw=-0.704 room=3.146
# feasible by reference: reference: a way with grasp end-, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 14542676 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.111 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.030 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 40.336 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 14542676 nodes expanded)
name: turned-slot_test2_003
bounds: [-1.723, -2.482, 1.723, 1.723]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [0.559, 0.977]
object: {name: bar, shape: {box: [0.996, 0.162, 0.100]}, start: [-0.826, 0.707, -0.704], mass: 0.3}
goal: {center: [0.467, -1.734], size: [0.192, 0.100]}
obstacles:
  - {shape: {box: [3.346, 0.100, 0.300]}, pose: [-0.000, 1.623]}
  - {shape: {box: [0.100, 3.146, 0.300]}, pose: [1.623, -0.000]}
  - {shape: {box: [0.100, 3.146, 0.300]}, pose: [-1.623, -0.000]}
  - {shape: {box: [1.110, 0.859, 0.300]}, pose: [1.118, -2.003]}
  - {shape: {box: [2.044, 0.859, 0.300]}, pose: [-0.651, -2.003]}
  - {shape: {box: [0.192, 0.100, 0.300]}, pose: [0.467, -2.382]}
