# sofa_test_056: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000057: agent_radius=0.120 box=0.388x0.194 doorway=0.288 wall=0.283 yaw=1.487 rooms=1.238+1.288x1.238
# feasible by reference: reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1414418 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.371 m along y, more than the 0.288 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.677 m) puts it wholly past the wall
# reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1414418 nodes expanded)
name: sofa_test_056
bounds: [-1.721, -0.769, 1.388, 0.769]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [0.882, -0.380]
object: {name: bar, shape: {box: [0.388, 0.194, 0.100]}, start: [0.619, 0.227, 1.487], mass: 0.3}
goal: {center: [-0.827, -0.359], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.009, 0.100, 0.300]}, pose: [-0.166, 0.669]}
  - {shape: {box: [3.009, 0.100, 0.300]}, pose: [-0.166, -0.669]}
  - {shape: {box: [0.100, 1.238, 0.300]}, pose: [1.288, -0.000]}
  - {shape: {box: [0.100, 1.238, 0.300]}, pose: [-1.621, -0.000]}
  - {shape: {box: [0.283, 0.834, 0.300]}, pose: [-0.142, 0.202]}
  - {shape: {box: [0.283, 0.116, 0.300]}, pose: [-0.142, -0.561]}
