# sofa_test_026: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000027: agent_radius=0.130 box=0.400x0.191 doorway=0.300 wall=0.228 yaw=1.334 rooms=1.256+1.300x1.256
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1387318 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.382 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.628 m) puts it wholly past the wall
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1387318 nodes expanded)
name: sofa_test_026
bounds: [-1.406, -0.778, 1.678, 0.778]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.041, 0.359]
object: {name: bar, shape: {box: [0.400, 0.191, 0.100]}, start: [-0.628, -0.102, 1.334], mass: 0.3}
goal: {center: [0.778, 0.220], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.984, 0.100, 0.300]}, pose: [0.136, -0.678]}
  - {shape: {box: [2.984, 0.100, 0.300]}, pose: [0.136, 0.678]}
  - {shape: {box: [0.100, 1.256, 0.300]}, pose: [-1.306, 0.000]}
  - {shape: {box: [0.100, 1.256, 0.300]}, pose: [1.578, 0.000]}
  - {shape: {box: [0.228, 0.698, 0.300]}, pose: [0.114, -0.279]}
  - {shape: {box: [0.228, 0.258, 0.300]}, pose: [0.114, 0.499]}
