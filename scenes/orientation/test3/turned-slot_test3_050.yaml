# turned-slot_test3_050: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000053: agent_radius=0.200 bar=0.771x0.081 aspect=9.519 slot=0.127x0.607 yaw=-1.020 room=3.190
# feasible by reference: reference: a way with grasp end+, 13 yaw step(s) of 2.5 deg (grid 0.020 m, 13963110 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.071 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 58.442 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 13 yaw step(s) of 2.5 deg (grid 0.020 m, 13963110 nodes expanded)
name: turned-slot_test3_050
bounds: [-1.745, -1.745, 1.745, 2.352]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.729, -0.053]
object: {name: bar, shape: {box: [0.771, 0.081, 0.100]}, start: [-1.029, 0.170, -1.020], mass: 0.3}
goal: {center: [-0.793, 1.716], size: [0.127, 0.100]}
obstacles:
  - {shape: {box: [3.390, 0.100, 0.300]}, pose: [0.000, -1.645]}
  - {shape: {box: [0.100, 3.190, 0.300]}, pose: [-1.645, 0.000]}
  - {shape: {box: [0.100, 3.190, 0.300]}, pose: [1.645, 0.000]}
  - {shape: {box: [0.839, 0.707, 0.300]}, pose: [-1.276, 1.949]}
  - {shape: {box: [2.425, 0.707, 0.300]}, pose: [0.483, 1.949]}
  - {shape: {box: [0.127, 0.100, 0.300]}, pose: [-0.793, 2.252]}
