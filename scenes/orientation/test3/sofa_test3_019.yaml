# sofa_test3_019: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000020: agent_radius=0.180 box=0.500x0.188 doorway=0.400 wall=0.175 yaw=1.649 rooms=1.390+1.400x1.390
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1495983 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.477 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.625 m) puts it wholly past the wall
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1495983 nodes expanded)
name: sofa_test3_019
bounds: [-1.540, -0.845, 1.725, 0.845]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-1.050, -0.341]
object: {name: bar, shape: {box: [0.500, 0.188, 0.100]}, start: [-0.695, 0.302, -1.649], mass: 0.3}
goal: {center: [0.775, 0.193], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.165, 0.100, 0.300]}, pose: [0.093, 0.745]}
  - {shape: {box: [3.165, 0.100, 0.300]}, pose: [0.093, -0.745]}
  - {shape: {box: [0.100, 1.390, 0.300]}, pose: [-1.440, -0.000]}
  - {shape: {box: [0.100, 1.390, 0.300]}, pose: [1.625, -0.000]}
  - {shape: {box: [0.175, 0.302, 0.300]}, pose: [0.088, 0.544]}
  - {shape: {box: [0.175, 0.688, 0.300]}, pose: [0.088, -0.351]}
