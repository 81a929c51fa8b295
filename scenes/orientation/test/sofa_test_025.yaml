# sofa_test_025: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000026: agent_radius=0.210 box=0.660x0.238 doorway=0.460 wall=0.129 yaw=1.346 rooms=1.612+1.560x1.612
# feasible by reference: reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1777994 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.630 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.659 m) puts it wholly past the wall
# reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1777994 nodes expanded)
name: sofa_test_025
bounds: [-1.839, -0.956, 1.762, 0.956]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.183, -0.413]
object: {name: bar, shape: {box: [0.660, 0.238, 0.100]}, start: [0.806, 0.082, -1.346], mass: 0.3}
goal: {center: [-0.809, -0.100], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.501, 0.100, 0.300]}, pose: [-0.038, -0.856]}
  - {shape: {box: [3.501, 0.100, 0.300]}, pose: [-0.038, 0.856]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [1.662, 0.000]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [-1.739, 0.000]}
  - {shape: {box: [0.129, 0.476, 0.300]}, pose: [-0.065, -0.568]}
  - {shape: {box: [0.129, 0.676, 0.300]}, pose: [-0.065, 0.468]}
