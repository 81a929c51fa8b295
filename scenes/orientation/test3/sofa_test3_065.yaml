# sofa_test3_065: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000066: agent_radius=0.100 box=0.988x0.334 doorway=0.414 wall=0.153 yaw=1.567 rooms=1.816+1.888x1.816
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2014198 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.944 m along y, more than the 0.414 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.847 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2014198 nodes expanded)
name: sofa_test3_065
bounds: [-2.191, -1.058, 1.966, 1.058]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [1.563, 0.461]
object: {name: bar, shape: {box: [0.988, 0.334, 0.100]}, start: [0.908, -0.104, 1.567], mass: 0.3}
goal: {center: [-0.997, 0.532], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.057, 0.100, 0.300]}, pose: [-0.112, 0.958]}
  - {shape: {box: [4.057, 0.100, 0.300]}, pose: [-0.112, -0.958]}
  - {shape: {box: [0.100, 1.816, 0.300]}, pose: [1.866, -0.000]}
  - {shape: {box: [0.100, 1.816, 0.300]}, pose: [-2.091, -0.000]}
  - {shape: {box: [0.153, 0.169, 0.300]}, pose: [-0.077, 0.824]}
  - {shape: {box: [0.153, 1.233, 0.300]}, pose: [-0.077, -0.292]}
