# turned-slot_test3_055: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000058: agent_radius=0.230 bar=0.896x0.091 aspect=9.846 slot=0.143x0.674 yaw=0.589 room=3.374
# feasible by reference: reference: a way with grasp end-, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 14832877 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.076 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 33.747 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 14832877 nodes expanded)
name: turned-slot_test3_055
bounds: [-1.837, -1.837, 1.837, 2.511]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-0.698, -1.000]
object: {name: bar, shape: {box: [0.896, 0.091, 0.100]}, start: [0.994, 0.363, -0.589], mass: 0.3}
goal: {center: [0.493, 1.813], size: [0.143, 0.100]}
obstacles:
  - {shape: {box: [3.574, 0.100, 0.300]}, pose: [-0.000, -1.737]}
  - {shape: {box: [0.100, 3.374, 0.300]}, pose: [1.737, 0.000]}
  - {shape: {box: [0.100, 3.374, 0.300]}, pose: [-1.737, 0.000]}
  - {shape: {box: [1.223, 0.774, 0.300]}, pose: [1.176, 2.074]}
  - {shape: {box: [2.209, 0.774, 0.300]}, pose: [-0.683, 2.074]}
  - {shape: {box: [0.143, 0.100, 0.300]}, pose: [0.493, 2.411]}
