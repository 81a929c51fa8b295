# turned-slot_test2_035: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000040: agent_radius=0.140 bar=0.829x0.113 aspect=7.336 slot=0.153x0.652 yaw=0.437 room=2.694
# feasible by reference: reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 9240140 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 25.038 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 9240140 nodes expanded)
name: turned-slot_test2_035
bounds: [-1.497, -1.497, 1.497, 2.149]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-0.907, 1.049]
object: {name: bar, shape: {box: [0.829, 0.113, 0.100]}, start: [-0.354, 0.293, -0.437], mass: 0.3}
goal: {center: [-0.165, 1.484], size: [0.153, 0.100]}
obstacles:
  - {shape: {box: [2.894, 0.100, 0.300]}, pose: [-0.000, -1.397]}
  - {shape: {box: [0.100, 2.694, 0.300]}, pose: [1.397, 0.000]}
  - {shape: {box: [0.100, 2.694, 0.300]}, pose: [-1.397, 0.000]}
  - {shape: {box: [1.536, 0.752, 0.300]}, pose: [0.679, 1.723]}
  - {shape: {box: [1.206, 0.752, 0.300]}, pose: [-0.844, 1.723]}
  - {shape: {box: [0.153, 0.100, 0.300]}, pose: [-0.165, 2.049]}
