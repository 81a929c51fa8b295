# turned-slot_test2_002: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000002: agent_radius=0.250 bar=1.191x0.156 aspect=7.635 slot=0.214x0.854 yaw=0.959 room=3.754
# feasible by reference: reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 17104733 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.108 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 54.947 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 17104733 nodes expanded)
name: turned-slot_test2_002
bounds: [-2.027, -2.881, 2.027, 2.027]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [1.142, 1.206]
object: {name: bar, shape: {box: [1.191, 0.156, 0.100]}, start: [0.101, 0.458, 0.959], mass: 0.3}
goal: {center: [0.660, -2.035], size: [0.214, 0.100]}
obstacles:
  - {shape: {box: [3.954, 0.100, 0.300]}, pose: [-0.000, 1.927]}
  - {shape: {box: [0.100, 3.754, 0.300]}, pose: [1.927, -0.000]}
  - {shape: {box: [0.100, 3.754, 0.300]}, pose: [-1.927, -0.000]}
  - {shape: {box: [1.210, 0.954, 0.300]}, pose: [1.372, -2.354]}
  - {shape: {box: [2.530, 0.954, 0.300]}, pose: [-0.712, -2.354]}
  - {shape: {box: [0.214, 0.100, 0.300]}, pose: [0.660, -2.781]}
