# sofa_test_054: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000055: agent_radius=0.240 box=0.620x0.153 doorway=0.520 wall=0.225 yaw=1.772 rooms=1.502+1.520x1.502
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1462281 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.735 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1462281 nodes expanded)
name: sofa_test_054
bounds: [-1.895, -0.901, 1.652, 0.901]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [1.186, -0.371]
object: {name: bar, shape: {box: [0.620, 0.153, 0.100]}, start: [0.751, 0.103, -1.772], mass: 0.3}
goal: {center: [-0.885, -0.336], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.447, 0.100, 0.300]}, pose: [-0.122, -0.801]}
  - {shape: {box: [3.447, 0.100, 0.300]}, pose: [-0.122, 0.801]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [1.552, 0.000]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [-1.795, 0.000]}
  - {shape: {box: [0.225, 0.155, 0.300]}, pose: [-0.113, -0.674]}
  - {shape: {box: [0.225, 0.827, 0.300]}, pose: [-0.113, 0.338]}
