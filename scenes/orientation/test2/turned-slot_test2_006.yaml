# turned-slot_test2_006: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000008: agent_radius=0.170 bar=0.874x0.114 aspect=7.667 slot=0.146x0.674 yaw=1.131 room=3.188
# feasible by reference: reference: a way with grasp end+, 62 yaw step(s) of 2.5 deg (grid 0.020 m, 14204040 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 64.802 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 62 yaw step(s) of 2.5 deg (grid 0.020 m, 14204040 nodes expanded)
name: turned-slot_test2_006
bounds: [-1.744, -1.744, 1.744, 2.418]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.998, 1.311]
object: {name: bar, shape: {box: [0.874, 0.114, 0.100]}, start: [-0.146, -0.066, 1.131], mass: 0.3}
goal: {center: [0.773, 1.731], size: [0.146, 0.100]}
obstacles:
  - {shape: {box: [3.388, 0.100, 0.300]}, pose: [0.000, -1.644]}
  - {shape: {box: [0.100, 3.188, 0.300]}, pose: [-1.644, 0.000]}
  - {shape: {box: [0.100, 3.188, 0.300]}, pose: [1.644, 0.000]}
  - {shape: {box: [2.394, 0.774, 0.300]}, pose: [-0.497, 1.981]}
  - {shape: {box: [0.848, 0.774, 0.300]}, pose: [1.270, 1.981]}
  - {shape: {box: [0.146, 0.100, 0.300]}, pose: [0.773, 2.318]}
