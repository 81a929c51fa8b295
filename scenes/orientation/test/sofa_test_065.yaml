# sofa_test_065: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000066: agent_radius=0.250 box=0.640x0.167 doorway=0.540 wall=0.159 yaw=1.729 rooms=1.552+1.540x1.552
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1542218 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1542218 nodes expanded)
name: sofa_test_065
bounds: [-1.849, -0.926, 1.702, 0.926]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [0.349, 0.266]
object: {name: bar, shape: {box: [0.640, 0.167, 0.100]}, start: [0.776, -0.220, 1.729], mass: 0.3}
goal: {center: [-0.829, 0.310], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [-0.074, 0.826]}
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [-0.074, -0.826]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [1.602, -0.000]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [-1.749, -0.000]}
  - {shape: {box: [0.159, 0.196, 0.300]}, pose: [-0.080, 0.678]}
  - {shape: {box: [0.159, 0.816, 0.300]}, pose: [-0.080, -0.368]}
