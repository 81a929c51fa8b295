# turned-slot_test3_034: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000037: agent_radius=0.170 bar=1.109x0.255 aspect=4.349 slot=0.307x0.863 yaw=-1.040 room=3.932
# feasible by reference: reference: a way with grasp end+, 60 yaw step(s) of 2.5 deg (grid 0.020 m, 21551456 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.158 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 59.588 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 60 yaw step(s) of 2.5 deg (grid 0.020 m, 21551456 nodes expanded)
name: turned-slot_test3_034
bounds: [-2.116, -2.116, 2.116, 2.979]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-1.380, 0.922]
object: {name: bar, shape: {box: [1.109, 0.255, 0.100]}, start: [0.969, -0.246, 1.040], mass: 0.3}
goal: {center: [-0.854, 2.174], size: [0.307, 0.100]}
obstacles:
  - {shape: {box: [4.132, 0.100, 0.300]}, pose: [-0.000, -2.016]}
  - {shape: {box: [0.100, 3.932, 0.300]}, pose: [2.016, 0.000]}
  - {shape: {box: [0.100, 3.932, 0.300]}, pose: [-2.016, 0.000]}
  - {shape: {box: [2.766, 0.963, 0.300]}, pose: [0.683, 2.448]}
  - {shape: {box: [1.058, 0.963, 0.300]}, pose: [-1.537, 2.448]}
  - {shape: {box: [0.307, 0.100, 0.300]}, pose: [-0.854, 2.879]}
