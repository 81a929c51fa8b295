# sofa_test2_008: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000008: agent_radius=0.150 box=0.688x0.237 doorway=0.340 wall=0.176 yaw=1.751 rooms=1.536+1.588x1.536
# feasible by reference: reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1658796 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.657 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.720 m) puts it wholly past the wall
# reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1658796 nodes expanded)
name: sofa_test2_008
bounds: [-1.914, -0.918, 1.686, 0.918]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [1.299, 0.515]
object: {name: bar, shape: {box: [0.688, 0.237, 0.100]}, start: [0.768, 0.026, 1.751], mass: 0.3}
goal: {center: [-0.870, 0.493], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.500, 0.100, 0.300]}, pose: [-0.114, 0.818]}
  - {shape: {box: [3.500, 0.100, 0.300]}, pose: [-0.114, -0.818]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [1.586, -0.000]}
  - {shape: {box: [0.100, 1.536, 0.300]}, pose: [-1.814, -0.000]}
  - {shape: {box: [0.176, 0.105, 0.300]}, pose: [-0.088, 0.716]}
  - {shape: {box: [0.176, 1.091, 0.300]}, pose: [-0.088, -0.223]}
