# turned-slot_test_006: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000007: agent_radius=0.240 bar=0.854x0.105 aspect=8.133 slot=0.165x0.659 yaw=0.838 room=2.924
# feasible by reference: reference: a way with grasp end-, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 9364343 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.060 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 48.014 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 9364343 nodes expanded)
name: turned-slot_test_006
bounds: [-1.612, -1.612, 1.612, 2.271]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.031, 0.675]
object: {name: bar, shape: {box: [0.854, 0.105, 0.100]}, start: [0.056, -0.912, -0.838], mass: 0.3}
goal: {center: [0.684, 1.594], size: [0.165, 0.100]}
obstacles:
  - {shape: {box: [3.124, 0.100, 0.300]}, pose: [-0.000, -1.512]}
  - {shape: {box: [0.100, 2.924, 0.300]}, pose: [1.512, 0.000]}
  - {shape: {box: [0.100, 2.924, 0.300]}, pose: [-1.512, 0.000]}
  - {shape: {box: [0.796, 0.759, 0.300]}, pose: [1.164, 1.842]}
  - {shape: {box: [2.164, 0.759, 0.300]}, pose: [-0.480, 1.842]}
  - {shape: {box: [0.165, 0.100, 0.300]}, pose: [0.684, 2.171]}
