# turned-slot_test3_035: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000038: agent_radius=0.180 bar=0.704x0.091 aspect=7.736 slot=0.121x0.578 yaw=-0.246 room=2.556
# feasible by reference: reference: a way with grasp end-, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 9778231 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.076 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.030 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 14.095 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 9778231 nodes expanded)
name: turned-slot_test3_035
bounds: [-1.428, -1.428, 1.428, 2.006]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [0.106, -0.840]
object: {name: bar, shape: {box: [0.704, 0.091, 0.100]}, start: [-0.524, -0.165, -0.246], mass: 0.3}
goal: {center: [0.250, 1.404], size: [0.121, 0.100]}
obstacles:
  - {shape: {box: [2.756, 0.100, 0.300]}, pose: [0.000, -1.328]}
  - {shape: {box: [0.100, 2.556, 0.300]}, pose: [-1.328, 0.000]}
  - {shape: {box: [0.100, 2.556, 0.300]}, pose: [1.328, 0.000]}
  - {shape: {box: [1.568, 0.678, 0.300]}, pose: [-0.594, 1.617]}
  - {shape: {box: [1.068, 0.678, 0.300]}, pose: [0.844, 1.617]}
  - {shape: {box: [0.121, 0.100, 0.300]}, pose: [0.250, 1.906]}
