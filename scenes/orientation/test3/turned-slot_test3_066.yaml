# turned-slot_test3_066: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000070: agent_radius=0.130 bar=0.836x0.098 aspect=8.531 slot=0.128x0.647 yaw=-0.615 room=2.994
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 12894467 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.030 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 35.237 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 12894467 nodes expanded)
name: turned-slot_test3_066
bounds: [-1.647, -2.294, 1.647, 1.647]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [0.897, -1.202]
object: {name: bar, shape: {box: [0.836, 0.098, 0.100]}, start: [-0.808, 0.764, -0.615], mass: 0.3}
goal: {center: [-0.264, -1.626], size: [0.128, 0.100]}
obstacles:
  - {shape: {box: [3.194, 0.100, 0.300]}, pose: [-0.000, 1.547]}
  - {shape: {box: [0.100, 2.994, 0.300]}, pose: [1.547, -0.000]}
  - {shape: {box: [0.100, 2.994, 0.300]}, pose: [-1.547, -0.000]}
  - {shape: {box: [1.797, 0.747, 0.300]}, pose: [0.699, -1.871]}
  - {shape: {box: [1.269, 0.747, 0.300]}, pose: [-0.963, -1.871]}
  - {shape: {box: [0.128, 0.100, 0.300]}, pose: [-0.264, -2.194]}
