# sofa_test_046: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000047: agent_radius=0.100 box=0.401x0.173 doorway=0.271 wall=0.287 yaw=1.743 rooms=1.202+1.301x1.202
# feasible by reference: reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1394694 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.383 m along y, more than the 0.271 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.688 m) puts it wholly past the wall
# reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1394694 nodes expanded)
name: sofa_test_046
bounds: [-1.738, -0.751, 1.352, 0.751]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [0.376, 0.411]
object: {name: bar, shape: {box: [0.401, 0.173, 0.100]}, start: [0.601, -0.122, 1.743], mass: 0.3}
goal: {center: [-0.837, -0.013], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.990, 0.100, 0.300]}, pose: [-0.193, 0.651]}
  - {shape: {box: [2.990, 0.100, 0.300]}, pose: [-0.193, -0.651]}
  - {shape: {box: [0.100, 1.202, 0.300]}, pose: [1.252, -0.000]}
  - {shape: {box: [0.100, 1.202, 0.300]}, pose: [-1.638, -0.000]}
  - {shape: {box: [0.287, 0.479, 0.300]}, pose: [-0.144, 0.362]}
  - {shape: {box: [0.287, 0.452, 0.300]}, pose: [-0.144, -0.375]}
