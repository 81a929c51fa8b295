# sofa_test_070: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000071: agent_radius=0.250 box=0.914x0.328 doorway=0.540 wall=0.166 yaw=1.338 rooms=1.974+1.814x1.974
# feasible by reference: reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 2377858 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.873 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.823 m) puts it wholly past the wall
# reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 2377858 nodes expanded)
name: sofa_test_070
bounds: [-2.130, -1.137, 2.124, 1.137]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [1.646, -0.425]
object: {name: bar, shape: {box: [0.914, 0.328, 0.100]}, start: [0.987, 0.192, -1.338], mass: 0.3}
goal: {center: [-0.973, 0.145], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.154, 0.100, 0.300]}, pose: [-0.003, -1.037]}
  - {shape: {box: [4.154, 0.100, 0.300]}, pose: [-0.003, 1.037]}
  - {shape: {box: [0.100, 1.974, 0.300]}, pose: [2.024, 0.000]}
  - {shape: {box: [0.100, 1.974, 0.300]}, pose: [-2.030, 0.000]}
  - {shape: {box: [0.166, 0.862, 0.300]}, pose: [-0.083, -0.556]}
  - {shape: {box: [0.166, 0.572, 0.300]}, pose: [-0.083, 0.701]}
