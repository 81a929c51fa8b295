# sofa_test_048: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000049: agent_radius=0.220 box=0.580x0.220 doorway=0.480 wall=0.236 yaw=1.291 rooms=1.554+1.480x1.554
# feasible by reference: reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 1461145 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.726 m) puts it wholly past the wall
# reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 1461145 nodes expanded)
name: sofa_test_048
bounds: [-1.866, -0.927, 1.704, 0.927]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [1.075, 0.340]
object: {name: bar, shape: {box: [0.580, 0.220, 0.100]}, start: [0.777, -0.331, 1.291], mass: 0.3}
goal: {center: [-0.876, -0.325], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.470, 0.100, 0.300]}, pose: [-0.081, 0.827]}
  - {shape: {box: [3.470, 0.100, 0.300]}, pose: [-0.081, -0.827]}
  - {shape: {box: [0.100, 1.554, 0.300]}, pose: [1.604, -0.000]}
  - {shape: {box: [0.100, 1.554, 0.300]}, pose: [-1.766, -0.000]}
  - {shape: {box: [0.236, 0.862, 0.300]}, pose: [-0.118, 0.346]}
  - {shape: {box: [0.236, 0.212, 0.300]}, pose: [-0.118, -0.671]}
