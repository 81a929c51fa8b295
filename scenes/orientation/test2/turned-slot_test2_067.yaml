# turned-slot_test2_067: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000076: agent_radius=0.120 bar=0.652x0.142 aspect=4.592 slot=0.176x0.577 yaw=0.945 room=2.700
# feasible by reference: reference: a way with grasp end-, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 11875395 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.101 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 54.145 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 11875395 nodes expanded)
name: turned-slot_test2_067
bounds: [-1.500, -2.077, 1.500, 1.500]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [0.278, -0.363]
object: {name: bar, shape: {box: [0.652, 0.142, 0.100]}, start: [0.551, 0.832, -0.945], mass: 0.3}
goal: {center: [0.415, -1.501], size: [0.176, 0.100]}
obstacles:
  - {shape: {box: [2.900, 0.100, 0.300]}, pose: [0.000, 1.400]}
  - {shape: {box: [0.100, 2.700, 0.300]}, pose: [-1.400, -0.000]}
  - {shape: {box: [0.100, 2.700, 0.300]}, pose: [1.400, -0.000]}
  - {shape: {box: [1.777, 0.677, 0.300]}, pose: [-0.562, -1.689]}
  - {shape: {box: [0.947, 0.677, 0.300]}, pose: [0.977, -1.689]}
  - {shape: {box: [0.176, 0.100, 0.300]}, pose: [0.415, -1.977]}
