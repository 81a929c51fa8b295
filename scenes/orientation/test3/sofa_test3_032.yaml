# sofa_test3_032: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000033: agent_radius=0.170 box=0.515x0.285 doorway=0.380 wall=0.213 yaw=1.863 rooms=1.546+1.415x1.546
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1918682 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.492 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.671 m) puts it wholly past the wall
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1918682 nodes expanded)
name: sofa_test3_032
bounds: [-1.778, -0.923, 1.696, 0.923]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [0.470, 0.373]
object: {name: bar, shape: {box: [0.515, 0.285, 0.100]}, start: [0.773, -0.334, 1.863], mass: 0.3}
goal: {center: [-0.821, -0.201], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.374, 0.100, 0.300]}, pose: [-0.041, 0.823]}
  - {shape: {box: [3.374, 0.100, 0.300]}, pose: [-0.041, -0.823]}
  - {shape: {box: [0.100, 1.546, 0.300]}, pose: [1.596, -0.000]}
  - {shape: {box: [0.100, 1.546, 0.300]}, pose: [-1.678, -0.000]}
  - {shape: {box: [0.213, 0.784, 0.300]}, pose: [-0.107, 0.381]}
  - {shape: {box: [0.213, 0.382, 0.300]}, pose: [-0.107, -0.582]}
