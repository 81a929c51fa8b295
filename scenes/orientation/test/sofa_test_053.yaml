# sofa_test_053: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000054: agent_radius=0.190 box=0.532x0.254 doorway=0.420 wall=0.283 yaw=1.783 rooms=1.536+1.432x1.536
# feasible by reference: reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1802542 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.508 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.749 m) puts it wholly past the wall
# reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1802542 nodes expanded)
name: sofa_test_053
bounds: [-1.865, -0.918, 1.686, 0.918]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.449, 0.487]
object: {name: bar, shape: {box: [0.532, 0.254, 0.100]}, start: [0.768, -0.036, 1.783], mass: 0.3}
goal: {center: [-0.899, 0.001], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [-0.089, 0.818]}
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [-0.089, -0.818]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [1.586, -0.000]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [-1.765, -0.000]}
  - {shape: {box: [0.283, 0.557, 0.300]}, pose: [-0.142, 0.490]}
  - {shape: {box: [0.283, 0.559, 0.300]}, pose: [-0.142, -0.489]}
