# turned-slot_test3_007: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000007: agent_radius=0.220 bar=1.168x0.122 aspect=9.574 slot=0.174x0.825 yaw=-0.221 room=3.516
# feasible by reference: reference: a way with grasp end-, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 15873227 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 12.662 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 15873227 nodes expanded)
name: turned-slot_test3_007
bounds: [-1.908, -2.733, 1.908, 1.908]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-1.299, -1.152]
object: {name: bar, shape: {box: [1.168, 0.122, 0.100]}, start: [1.068, 0.754, 0.221], mass: 0.3}
goal: {center: [-0.694, -1.899], size: [0.174, 0.100]}
obstacles:
  - {shape: {box: [3.716, 0.100, 0.300]}, pose: [0.000, 1.808]}
  - {shape: {box: [0.100, 3.516, 0.300]}, pose: [-1.808, -0.000]}
  - {shape: {box: [0.100, 3.516, 0.300]}, pose: [1.808, -0.000]}
  - {shape: {box: [1.077, 0.925, 0.300]}, pose: [-1.320, -2.221]}
  - {shape: {box: [2.465, 0.925, 0.300]}, pose: [0.626, -2.221]}
  - {shape: {box: [0.174, 0.100, 0.300]}, pose: [-0.694, -2.633]}
