# sofa_test_062: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000063: agent_radius=0.200 box=0.540x0.154 doorway=0.440 wall=0.142 yaw=1.666 rooms=1.390+1.440x1.390
# feasible by reference: reference: a way with grasp end-, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1403502 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.612 m) puts it wholly past the wall
# reference: a way with grasp end-, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1403502 nodes expanded)
name: sofa_test_062
bounds: [-1.732, -0.845, 1.540, 0.845]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.280, 0.328]
object: {name: bar, shape: {box: [0.540, 0.154, 0.100]}, start: [0.695, -0.051, -1.666], mass: 0.3}
goal: {center: [-0.762, -0.223], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.172, 0.100, 0.300]}, pose: [-0.096, -0.745]}
  - {shape: {box: [3.172, 0.100, 0.300]}, pose: [-0.096, 0.745]}
  - {shape: {box: [0.100, 1.390, 0.300]}, pose: [1.440, 0.000]}
  - {shape: {box: [0.100, 1.390, 0.300]}, pose: [-1.632, 0.000]}
  - {shape: {box: [0.142, 0.252, 0.300]}, pose: [-0.071, -0.569]}
  - {shape: {box: [0.142, 0.698, 0.300]}, pose: [-0.071, 0.346]}
