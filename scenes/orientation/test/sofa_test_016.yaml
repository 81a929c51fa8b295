# sofa_test_016: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000016: agent_radius=0.100 box=0.888x0.314 doorway=0.388 wall=0.281 yaw=1.398 rooms=1.714+1.788x1.714
# feasible by reference: reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1980034 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.848 m along y, more than the 0.388 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.925 m) puts it wholly past the wall
# reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1980034 nodes expanded)
name: sofa_test_016
bounds: [-1.864, -1.007, 2.219, 1.007]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-1.562, 0.187]
object: {name: bar, shape: {box: [0.888, 0.314, 0.100]}, start: [-0.857, -0.068, 1.398], mass: 0.3}
goal: {center: [1.075, -0.363], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.983, 0.100, 0.300]}, pose: [0.178, -0.907]}
  - {shape: {box: [3.983, 0.100, 0.300]}, pose: [0.178, 0.907]}
  - {shape: {box: [0.100, 1.714, 0.300]}, pose: [-1.764, 0.000]}
  - {shape: {box: [0.100, 1.714, 0.300]}, pose: [2.119, 0.000]}
  - {shape: {box: [0.281, 0.300, 0.300]}, pose: [0.141, -0.707]}
  - {shape: {box: [0.281, 1.026, 0.300]}, pose: [0.141, 0.344]}
