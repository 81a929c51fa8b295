# sofa_test_064: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000065: agent_radius=0.250 box=0.646x0.290 doorway=0.540 wall=0.169 yaw=1.290 rooms=1.758+1.546x1.758
# feasible by reference: reference: a way with grasp end-, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 2065209 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.617 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.692 m) puts it wholly past the wall
# reference: a way with grasp end-, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 2065209 nodes expanded)
name: sofa_test_064
bounds: [-1.908, -1.029, 1.865, 1.029]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-1.054, 0.505]
object: {name: bar, shape: {box: [0.646, 0.290, 0.100]}, start: [-0.879, -0.195, -1.290], mass: 0.3}
goal: {center: [0.842, 0.091], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.673, 0.100, 0.300]}, pose: [-0.021, 0.929]}
  - {shape: {box: [3.673, 0.100, 0.300]}, pose: [-0.021, -0.929]}
  - {shape: {box: [0.100, 1.758, 0.300]}, pose: [-1.808, -0.000]}
  - {shape: {box: [0.100, 1.758, 0.300]}, pose: [1.765, -0.000]}
  - {shape: {box: [0.169, 0.518, 0.300]}, pose: [0.085, 0.620]}
  - {shape: {box: [0.169, 0.700, 0.300]}, pose: [0.085, -0.529]}
