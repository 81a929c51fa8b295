# turned-slot_test_049: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000055: agent_radius=0.170 bar=0.925x0.127 aspect=7.283 slot=0.177x0.707 yaw=-0.782 room=3.066
# feasible by reference: reference: a way with grasp end+, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 12145236 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 44.805 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 12145236 nodes expanded)
name: turned-slot_test_049
bounds: [-1.683, -1.683, 1.683, 2.390]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.583, -0.673]
object: {name: bar, shape: {box: [0.925, 0.127, 0.100]}, start: [-0.005, -0.079, -0.782], mass: 0.3}
goal: {center: [0.757, 1.677], size: [0.177, 0.100]}
obstacles:
  - {shape: {box: [3.266, 0.100, 0.300]}, pose: [0.000, -1.583]}
  - {shape: {box: [0.100, 3.066, 0.300]}, pose: [-1.583, 0.000]}
  - {shape: {box: [0.100, 3.066, 0.300]}, pose: [1.583, 0.000]}
  - {shape: {box: [2.302, 0.807, 0.300]}, pose: [-0.482, 1.937]}
  - {shape: {box: [0.788, 0.807, 0.300]}, pose: [1.239, 1.937]}
  - {shape: {box: [0.177, 0.100, 0.300]}, pose: [0.757, 2.290]}
