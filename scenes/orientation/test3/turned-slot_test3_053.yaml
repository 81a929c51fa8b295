# turned-slot_test3_053: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000056: agent_radius=0.200 bar=1.194x0.198 aspect=6.030 slot=0.254x0.876 yaw=-0.873 room=4.150
# feasible by reference: reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 24004191 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.129 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 50.019 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 24004191 nodes expanded)
name: turned-slot_test3_053
bounds: [-2.225, -3.101, 2.225, 2.225]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.086, 0.422]
object: {name: bar, shape: {box: [1.194, 0.198, 0.100]}, start: [1.187, 0.676, -0.873], mass: 0.3}
goal: {center: [-0.309, -2.254], size: [0.254, 0.100]}
obstacles:
  - {shape: {box: [4.350, 0.100, 0.300]}, pose: [-0.000, 2.125]}
  - {shape: {box: [0.100, 4.150, 0.300]}, pose: [2.125, -0.000]}
  - {shape: {box: [0.100, 4.150, 0.300]}, pose: [-2.125, -0.000]}
  - {shape: {box: [2.357, 0.976, 0.300]}, pose: [0.997, -2.563]}
  - {shape: {box: [1.739, 0.976, 0.300]}, pose: [-1.306, -2.563]}
  - {shape: {box: [0.254, 0.100, 0.300]}, pose: [-0.309, -3.001]}
