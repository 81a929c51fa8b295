# turned-slot_test2_061: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000070: agent_radius=0.120 bar=0.749x0.098 aspect=7.643 slot=0.132x0.604 yaw=-0.210 room=2.926
# feasible by reference: reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 13553868 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 12.032 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 13553868 nodes expanded)
name: turned-slot_test2_061
bounds: [-1.613, -1.613, 1.613, 2.217]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-0.981, 0.892]
object: {name: bar, shape: {box: [0.749, 0.098, 0.100]}, start: [0.776, 0.828, 0.210], mass: 0.3}
goal: {center: [0.075, 1.592], size: [0.132, 0.100]}
obstacles:
  - {shape: {box: [3.126, 0.100, 0.300]}, pose: [-0.000, -1.513]}
  - {shape: {box: [0.100, 2.926, 0.300]}, pose: [1.513, 0.000]}
  - {shape: {box: [0.100, 2.926, 0.300]}, pose: [-1.513, 0.000]}
  - {shape: {box: [1.422, 0.704, 0.300]}, pose: [0.852, 1.815]}
  - {shape: {box: [1.572, 0.704, 0.300]}, pose: [-0.777, 1.815]}
  - {shape: {box: [0.132, 0.100, 0.300]}, pose: [0.075, 2.117]}
