# sofa_test3_025: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000026: agent_radius=0.130 box=0.451x0.241 doorway=0.313 wall=0.200 yaw=1.654 rooms=1.368+1.351x1.368
# feasible by reference: reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1643354 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.431 m along y, more than the 0.313 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.625 m) puts it wholly past the wall
# reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1643354 nodes expanded)
name: sofa_test3_025
bounds: [-1.701, -0.834, 1.518, 0.834]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [0.545, 0.319]
object: {name: bar, shape: {box: [0.451, 0.241, 0.100]}, start: [0.684, -0.301, 1.654], mass: 0.3}
goal: {center: [-0.776, -0.284], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.119, 0.100, 0.300]}, pose: [-0.091, 0.734]}
  - {shape: {box: [3.119, 0.100, 0.300]}, pose: [-0.091, -0.734]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [1.418, -0.000]}
  - {shape: {box: [0.100, 1.368, 0.300]}, pose: [-1.601, -0.000]}
  - {shape: {box: [0.200, 0.812, 0.300]}, pose: [-0.100, 0.278]}
  - {shape: {box: [0.200, 0.244, 0.300]}, pose: [-0.100, -0.562]}
