# sofa_test_063: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000064: agent_radius=0.160 box=0.647x0.325 doorway=0.392 wall=0.274 yaw=1.390 rooms=1.666+1.547x1.666
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 2082440 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.618 m along y, more than the 0.392 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.798 m) puts it wholly past the wall
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 2082440 nodes expanded)
name: sofa_test_063
bounds: [-1.816, -0.983, 1.971, 0.983]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-0.363, -0.481]
object: {name: bar, shape: {box: [0.647, 0.325, 0.100]}, start: [-0.833, 0.213, -1.390], mass: 0.3}
goal: {center: [0.948, -0.281], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.687, 0.100, 0.300]}, pose: [0.078, 0.883]}
  - {shape: {box: [3.687, 0.100, 0.300]}, pose: [0.078, -0.883]}
  - {shape: {box: [0.100, 1.666, 0.300]}, pose: [-1.716, -0.000]}
  - {shape: {box: [0.100, 1.666, 0.300]}, pose: [1.871, -0.000]}
  - {shape: {box: [0.274, 0.918, 0.300]}, pose: [0.137, 0.374]}
  - {shape: {box: [0.274, 0.356, 0.300]}, pose: [0.137, -0.655]}
