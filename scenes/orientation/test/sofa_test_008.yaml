# sofa_test_008: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000008: agent_radius=0.200 box=0.878x0.303 doorway=0.440 wall=0.143 yaw=1.490 rooms=1.836+1.778x1.836
# feasible by reference: reference: a way with grasp end-, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 2124208 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.838 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.782 m) puts it wholly past the wall
# reference: a way with grasp end-, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 2124208 nodes expanded)
name: sofa_test_008
bounds: [-2.071, -1.068, 1.986, 1.068]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.631, 0.577]
object: {name: bar, shape: {box: [0.878, 0.303, 0.100]}, start: [0.918, -0.154, -1.490], mass: 0.3}
goal: {center: [-0.932, 0.188], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.957, 0.100, 0.300]}, pose: [-0.042, -0.968]}
  - {shape: {box: [3.957, 0.100, 0.300]}, pose: [-0.042, 0.968]}
  - {shape: {box: [0.100, 1.836, 0.300]}, pose: [1.886, 0.000]}
  - {shape: {box: [0.100, 1.836, 0.300]}, pose: [-1.971, 0.000]}
  - {shape: {box: [0.143, 0.886, 0.300]}, pose: [-0.072, -0.475]}
  - {shape: {box: [0.143, 0.510, 0.300]}, pose: [-0.072, 0.663]}
