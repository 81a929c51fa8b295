# turned-slot_test2_046: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000052: agent_radius=0.170 bar=0.825x0.111 aspect=7.432 slot=0.159x0.648 yaw=-0.745 room=3.258
# feasible by reference: reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 15112584 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.085 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 42.685 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 15112584 nodes expanded)
name: turned-slot_test2_046
bounds: [-1.779, -1.779, 1.779, 2.427]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.723, -0.247]
object: {name: bar, shape: {box: [0.825, 0.111, 0.100]}, start: [-0.881, 0.801, 0.745], mass: 0.3}
goal: {center: [0.164, 1.764], size: [0.159, 0.100]}
obstacles:
  - {shape: {box: [3.458, 0.100, 0.300]}, pose: [-0.000, -1.679]}
  - {shape: {box: [0.100, 3.258, 0.300]}, pose: [1.679, 0.000]}
  - {shape: {box: [0.100, 3.258, 0.300]}, pose: [-1.679, 0.000]}
  - {shape: {box: [1.486, 0.748, 0.300]}, pose: [0.986, 2.003]}
  - {shape: {box: [1.814, 0.748, 0.300]}, pose: [-0.822, 2.003]}
  - {shape: {box: [0.159, 0.100, 0.300]}, pose: [0.164, 2.327]}
