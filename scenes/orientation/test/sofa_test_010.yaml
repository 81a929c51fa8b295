# sofa_test_010: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000010: agent_radius=0.220 box=0.580x0.225 doorway=0.480 wall=0.231 yaw=1.567 rooms=1.562+1.480x1.562
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1711448 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.721 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1711448 nodes expanded)
name: sofa_test_010
bounds: [-1.861, -0.931, 1.712, 0.931]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [0.866, 0.450]
object: {name: bar, shape: {box: [0.580, 0.225, 0.100]}, start: [0.781, -0.355, 1.567], mass: 0.3}
goal: {center: [-0.871, -0.409], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.473, 0.100, 0.300]}, pose: [-0.075, 0.831]}
  - {shape: {box: [3.473, 0.100, 0.300]}, pose: [-0.075, -0.831]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [1.612, -0.000]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [-1.761, -0.000]}
  - {shape: {box: [0.231, 0.950, 0.300]}, pose: [-0.116, 0.306]}
  - {shape: {box: [0.231, 0.132, 0.300]}, pose: [-0.116, -0.715]}
