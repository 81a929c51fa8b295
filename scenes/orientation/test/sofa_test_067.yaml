# sofa_test_067: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000068: agent_radius=0.110 box=0.428x0.192 doorway=0.277 wall=0.189 yaw=1.747 rooms=1.240+1.328x1.240
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1387278 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.409 m along y, more than the 0.277 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.603 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1387278 nodes expanded)
name: sofa_test_067
bounds: [-1.390, -0.770, 1.667, 0.770]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.257, 0.220]
object: {name: bar, shape: {box: [0.428, 0.192, 0.100]}, start: [-0.620, -0.263, 1.747], mass: 0.3}
goal: {center: [0.753, -0.119], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.957, 0.100, 0.300]}, pose: [0.139, -0.670]}
  - {shape: {box: [2.957, 0.100, 0.300]}, pose: [0.139, 0.670]}
  - {shape: {box: [0.100, 1.240, 0.300]}, pose: [-1.290, 0.000]}
  - {shape: {box: [0.100, 1.240, 0.300]}, pose: [1.567, 0.000]}
  - {shape: {box: [0.189, 0.363, 0.300]}, pose: [0.095, -0.439]}
  - {shape: {box: [0.189, 0.601, 0.300]}, pose: [0.095, 0.320]}
