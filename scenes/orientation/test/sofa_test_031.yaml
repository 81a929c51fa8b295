# sofa_test_031: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000032: agent_radius=0.110 box=0.666x0.307 doorway=0.362 wall=0.221 yaw=1.566 rooms=1.568+1.566x1.568
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1892654 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.636 m along y, more than the 0.362 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.754 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1892654 nodes expanded)
name: sofa_test_031
bounds: [-1.937, -0.934, 1.718, 0.934]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.406, -0.216]
object: {name: bar, shape: {box: [0.666, 0.307, 0.100]}, start: [0.784, 0.306, -1.566], mass: 0.3}
goal: {center: [-0.904, -0.081], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.555, 0.100, 0.300]}, pose: [-0.110, -0.834]}
  - {shape: {box: [3.555, 0.100, 0.300]}, pose: [-0.110, 0.834]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [1.618, 0.000]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [-1.837, 0.000]}
  - {shape: {box: [0.221, 0.522, 0.300]}, pose: [-0.111, -0.523]}
  - {shape: {box: [0.221, 0.684, 0.300]}, pose: [-0.111, 0.442]}
