# turned-slot_test3_023: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000024: agent_radius=0.250 bar=0.863x0.161 aspect=5.360 slot=0.201x0.693 yaw=-0.986 room=3.064
# feasible by reference: reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 10117802 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.111 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 56.494 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 10117802 nodes expanded)
name: turned-slot_test3_023
bounds: [-1.682, -2.375, 1.682, 1.682]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.815, -0.518]
object: {name: bar, shape: {box: [0.863, 0.161, 0.100]}, start: [-0.233, 0.954, -0.986], mass: 0.3}
goal: {center: [-0.197, -1.693], size: [0.201, 0.100]}
obstacles:
  - {shape: {box: [3.264, 0.100, 0.300]}, pose: [-0.000, 1.582]}
  - {shape: {box: [0.100, 3.064, 0.300]}, pose: [1.582, -0.000]}
  - {shape: {box: [0.100, 3.064, 0.300]}, pose: [-1.582, -0.000]}
  - {shape: {box: [1.729, 0.793, 0.300]}, pose: [0.768, -1.929]}
  - {shape: {box: [1.335, 0.793, 0.300]}, pose: [-0.965, -1.929]}
  - {shape: {box: [0.201, 0.100, 0.300]}, pose: [-0.197, -2.275]}
