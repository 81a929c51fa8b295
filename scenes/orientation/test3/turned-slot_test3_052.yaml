# turned-slot_test3_052: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000055: agent_radius=0.200 bar=0.962x0.158 aspect=6.089 slot=0.210x0.740 yaw=1.052 room=3.238
# feasible by reference: reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 13477681 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.109 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 60.275 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 13477681 nodes expanded)
name: turned-slot_test3_052
bounds: [-1.769, -2.509, 1.769, 1.769]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-0.767, 0.695]
object: {name: bar, shape: {box: [0.962, 0.158, 0.100]}, start: [0.037, -0.426, 1.052], mass: 0.3}
goal: {center: [-0.563, -1.778], size: [0.210, 0.100]}
obstacles:
  - {shape: {box: [3.438, 0.100, 0.300]}, pose: [-0.000, 1.669]}
  - {shape: {box: [0.100, 3.238, 0.300]}, pose: [1.669, -0.000]}
  - {shape: {box: [0.100, 3.238, 0.300]}, pose: [-1.669, -0.000]}
  - {shape: {box: [2.177, 0.840, 0.300]}, pose: [0.631, -2.039]}
  - {shape: {box: [1.051, 0.840, 0.300]}, pose: [-1.194, -2.039]}
  - {shape: {box: [0.210, 0.100, 0.300]}, pose: [-0.563, -2.409]}
