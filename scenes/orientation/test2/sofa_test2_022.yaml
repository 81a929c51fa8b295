# sofa_test2_022: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000023: agent_radius=0.220 box=0.802x0.289 doorway=0.480 wall=0.241 yaw=1.770 rooms=1.796+1.702x1.796
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1775751 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.766 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.842 m) puts it wholly past the wall
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1775751 nodes expanded)
name: sofa_test2_022
bounds: [-1.946, -1.048, 2.093, 1.048]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-1.374, 0.603]
object: {name: bar, shape: {box: [0.802, 0.289, 0.100]}, start: [-0.898, -0.396, 1.770], mass: 0.3}
goal: {center: [0.992, -0.555], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.939, 0.100, 0.300]}, pose: [0.074, -0.948]}
  - {shape: {box: [3.939, 0.100, 0.300]}, pose: [0.074, 0.948]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [-1.846, 0.000]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [1.993, 0.000]}
  - {shape: {box: [0.241, 0.103, 0.300]}, pose: [0.121, -0.847]}
  - {shape: {box: [0.241, 1.213, 0.300]}, pose: [0.121, 0.292]}
