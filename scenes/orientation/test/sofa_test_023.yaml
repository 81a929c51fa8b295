# sofa_test_023: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000023: agent_radius=0.100 box=0.379x0.161 doorway=0.240 wall=0.175 yaw=1.407 rooms=1.180+1.279x1.180
# feasible by reference: reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1362849 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.362 m along y, more than the 0.240 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.565 m) puts it wholly past the wall
# reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1362849 nodes expanded)
name: sofa_test_023
bounds: [-1.330, -0.740, 1.604, 0.740]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.236, -0.192]
object: {name: bar, shape: {box: [0.379, 0.161, 0.100]}, start: [-0.590, 0.213, -1.407], mass: 0.3}
goal: {center: [0.714, -0.005], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.834, 0.100, 0.300]}, pose: [0.137, 0.640]}
  - {shape: {box: [2.834, 0.100, 0.300]}, pose: [0.137, -0.640]}
  - {shape: {box: [0.100, 1.180, 0.300]}, pose: [-1.230, -0.000]}
  - {shape: {box: [0.100, 1.180, 0.300]}, pose: [1.504, -0.000]}
  - {shape: {box: [0.175, 0.475, 0.300]}, pose: [0.088, 0.353]}
  - {shape: {box: [0.175, 0.465, 0.300]}, pose: [0.088, -0.358]}
