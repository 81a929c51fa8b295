# turned-slot_test3_024: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000025: agent_radius=0.240 bar=1.036x0.230 aspect=4.504 slot=0.288x0.813 yaw=0.595 room=3.698
# feasible by reference: reference: a way with grasp end+, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 17341675 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.145 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 34.091 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 17341675 nodes expanded)
name: turned-slot_test3_024
bounds: [-1.999, -1.999, 1.999, 2.812]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.879, 0.924]
object: {name: bar, shape: {box: [1.036, 0.230, 0.100]}, start: [-0.231, -0.399, -0.595], mass: 0.3}
goal: {center: [0.517, 2.044], size: [0.288, 0.100]}
obstacles:
  - {shape: {box: [3.898, 0.100, 0.300]}, pose: [-0.000, -1.899]}
  - {shape: {box: [0.100, 3.698, 0.300]}, pose: [1.899, 0.000]}
  - {shape: {box: [0.100, 3.698, 0.300]}, pose: [-1.899, 0.000]}
  - {shape: {box: [1.288, 0.913, 0.300]}, pose: [1.305, 2.306]}
  - {shape: {box: [2.322, 0.913, 0.300]}, pose: [-0.788, 2.306]}
  - {shape: {box: [0.288, 0.100, 0.300]}, pose: [0.517, 2.712]}
