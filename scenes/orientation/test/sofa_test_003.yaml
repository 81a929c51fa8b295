# sofa_test_003: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000003: agent_radius=0.160 box=0.574x0.251 doorway=0.360 wall=0.247 yaw=1.274 rooms=1.502+1.474x1.502
# feasible by reference: reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 1748639 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.548 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.734 m) puts it wholly past the wall
# reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 1748639 nodes expanded)
name: sofa_test_003
bounds: [-1.652, -0.901, 1.871, 0.901]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-0.805, -0.398]
object: {name: bar, shape: {box: [0.574, 0.251, 0.100]}, start: [-0.751, 0.259, -1.274], mass: 0.3}
goal: {center: [0.884, -0.256], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.423, 0.100, 0.300]}, pose: [0.110, 0.801]}
  - {shape: {box: [3.423, 0.100, 0.300]}, pose: [0.110, -0.801]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [-1.552, -0.000]}
  - {shape: {box: [0.100, 1.502, 0.300]}, pose: [1.771, -0.000]}
  - {shape: {box: [0.247, 0.827, 0.300]}, pose: [0.124, 0.338]}
  - {shape: {box: [0.247, 0.315, 0.300]}, pose: [0.124, -0.594]}
