# turned-slot_test3_054: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000057: agent_radius=0.190 bar=0.898x0.192 aspect=4.677 slot=0.248x0.725 yaw=-0.003 room=3.002
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 11105758 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.126 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 0.172 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 11105758 nodes expanded)
name: turned-slot_test3_054
bounds: [-1.651, -2.376, 1.651, 1.651]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-0.005, -1.041]
object: {name: bar, shape: {box: [0.898, 0.192, 0.100]}, start: [0.524, 0.456, -0.003], mass: 0.3}
goal: {center: [0.428, -1.677], size: [0.248, 0.100]}
obstacles:
  - {shape: {box: [3.202, 0.100, 0.300]}, pose: [-0.000, 1.551]}
  - {shape: {box: [0.100, 3.002, 0.300]}, pose: [1.551, -0.000]}
  - {shape: {box: [0.100, 3.002, 0.300]}, pose: [-1.551, -0.000]}
  - {shape: {box: [1.049, 0.825, 0.300]}, pose: [1.077, -1.914]}
  - {shape: {box: [1.905, 0.825, 0.300]}, pose: [-0.649, -1.914]}
  - {shape: {box: [0.248, 0.100, 0.300]}, pose: [0.428, -2.276]}
