# sofa_test_022: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000022: agent_radius=0.150 box=0.749x0.292 doorway=0.345 wall=0.197 yaw=1.761 rooms=1.658+1.649x1.658
# feasible by reference: reference: a way with grasp end+, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1918569 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.715 m along y, more than the 0.345 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.772 m) puts it wholly past the wall
# reference: a way with grasp end+, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1918569 nodes expanded)
name: sofa_test_022
bounds: [-1.808, -0.979, 1.996, 0.979]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-1.093, 0.280]
object: {name: bar, shape: {box: [0.749, 0.292, 0.100]}, start: [-0.829, -0.303, 1.761], mass: 0.3}
goal: {center: [0.922, 0.024], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.704, 0.100, 0.300]}, pose: [0.094, -0.879]}
  - {shape: {box: [3.704, 0.100, 0.300]}, pose: [0.094, 0.879]}
  - {shape: {box: [0.100, 1.658, 0.300]}, pose: [-1.708, 0.000]}
  - {shape: {box: [0.100, 1.658, 0.300]}, pose: [1.896, 0.000]}
  - {shape: {box: [0.197, 0.681, 0.300]}, pose: [0.099, -0.489]}
  - {shape: {box: [0.197, 0.633, 0.300]}, pose: [0.099, 0.513]}
