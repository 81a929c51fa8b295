# sofa_test3_057: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000058: agent_radius=0.220 box=0.580x0.220 doorway=0.480 wall=0.203 yaw=1.540 rooms=1.554+1.480x1.554
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1702330 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.693 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1702330 nodes expanded)
name: sofa_test3_057
bounds: [-1.833, -0.927, 1.704, 0.927]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [0.306, 0.415]
object: {name: bar, shape: {box: [0.580, 0.220, 0.100]}, start: [0.777, -0.139, 1.540], mass: 0.3}
goal: {center: [-0.843, -0.312], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.437, 0.100, 0.300]}, pose: [-0.065, 0.827]}
  - {shape: {box: [3.437, 0.100, 0.300]}, pose: [-0.065, -0.827]}
  - {shape: {box: [0.100, 1.554, 0.300]}, pose: [1.604, -0.000]}
  - {shape: {box: [0.100, 1.554, 0.300]}, pose: [-1.733, -0.000]}
  - {shape: {box: [0.203, 0.849, 0.300]}, pose: [-0.102, 0.353]}
  - {shape: {box: [0.203, 0.225, 0.300]}, pose: [-0.102, -0.665]}
