# sofa_test_015: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000015: agent_radius=0.200 box=0.540x0.216 doorway=0.440 wall=0.126 yaw=1.421 rooms=1.492+1.440x1.492
# feasible by reference: reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1652727 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.596 m) puts it wholly past the wall
# reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1652727 nodes expanded)
name: sofa_test_015
bounds: [-1.642, -0.896, 1.716, 0.896]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-0.513, -0.350]
object: {name: bar, shape: {box: [0.540, 0.216, 0.100]}, start: [-0.746, 0.352, -1.421], mass: 0.3}
goal: {center: [0.746, -0.239], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.258, 0.100, 0.300]}, pose: [0.037, 0.796]}
  - {shape: {box: [3.258, 0.100, 0.300]}, pose: [0.037, -0.796]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [-1.542, -0.000]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [1.616, -0.000]}
  - {shape: {box: [0.126, 0.765, 0.300]}, pose: [0.063, 0.364]}
  - {shape: {box: [0.126, 0.287, 0.300]}, pose: [0.063, -0.603]}
