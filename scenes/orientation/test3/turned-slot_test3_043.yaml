# turned-slot_test3_043: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000046: agent_radius=0.250 bar=0.746x0.089 aspect=8.382 slot=0.127x0.598 yaw=-0.352 room=3.012
# feasible by reference: reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 13499503 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 20.168 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 13499503 nodes expanded)
name: turned-slot_test3_043
bounds: [-1.656, -1.656, 1.656, 2.254]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [0.615, 1.116]
object: {name: bar, shape: {box: [0.746, 0.089, 0.100]}, start: [0.601, 0.107, 0.352], mass: 0.3}
goal: {center: [-0.446, 1.631], size: [0.127, 0.100]}
obstacles:
  - {shape: {box: [3.212, 0.100, 0.300]}, pose: [-0.000, -1.556]}
  - {shape: {box: [0.100, 3.012, 0.300]}, pose: [1.556, 0.000]}
  - {shape: {box: [0.100, 3.012, 0.300]}, pose: [-1.556, 0.000]}
  - {shape: {box: [1.989, 0.698, 0.300]}, pose: [0.612, 1.855]}
  - {shape: {box: [1.097, 0.698, 0.300]}, pose: [-1.058, 1.855]}
  - {shape: {box: [0.127, 0.100, 0.300]}, pose: [-0.446, 2.154]}
