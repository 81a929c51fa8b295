# turned-slot_test3_017: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000017: agent_radius=0.170 bar=0.888x0.097 aspect=9.155 slot=0.133x0.673 yaw=-0.071 room=3.198
# feasible by reference: reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 16427601 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 4.068 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 16427601 nodes expanded)
name: turned-slot_test3_017
bounds: [-1.749, -1.749, 1.749, 2.422]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.962, -0.094]
object: {name: bar, shape: {box: [0.888, 0.097, 0.100]}, start: [-0.306, -0.537, 0.071], mass: 0.3}
goal: {center: [0.253, 1.728], size: [0.133, 0.100]}
obstacles:
  - {shape: {box: [3.398, 0.100, 0.300]}, pose: [-0.000, -1.649]}
  - {shape: {box: [0.100, 3.198, 0.300]}, pose: [1.649, 0.000]}
  - {shape: {box: [0.100, 3.198, 0.300]}, pose: [-1.649, 0.000]}
  - {shape: {box: [1.380, 0.773, 0.300]}, pose: [1.009, 1.986]}
  - {shape: {box: [1.886, 0.773, 0.300]}, pose: [-0.756, 1.986]}
  - {shape: {box: [0.133, 0.100, 0.300]}, pose: [0.253, 2.322]}
