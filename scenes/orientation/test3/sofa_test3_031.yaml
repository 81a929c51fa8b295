# sofa_test3_031: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000032: agent_radius=0.150 box=0.483x0.179 doorway=0.340 wall=0.137 yaw=1.276 rooms=1.316+1.383x1.316
# feasible by reference: reference: a way with grasp end-, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1194690 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.461 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.579 m) puts it wholly past the wall
# reference: a way with grasp end-, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 1194690 nodes expanded)
name: sofa_test3_031
bounds: [-1.466, -0.808, 1.670, 0.808]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-0.364, -0.099]
object: {name: bar, shape: {box: [0.483, 0.179, 0.100]}, start: [-0.658, 0.309, 1.276], mass: 0.3}
goal: {center: [0.728, -0.346], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.036, 0.100, 0.300]}, pose: [0.102, -0.708]}
  - {shape: {box: [3.036, 0.100, 0.300]}, pose: [0.102, 0.708]}
  - {shape: {box: [0.100, 1.316, 0.300]}, pose: [-1.366, 0.000]}
  - {shape: {box: [0.100, 1.316, 0.300]}, pose: [1.570, 0.000]}
  - {shape: {box: [0.137, 0.142, 0.300]}, pose: [0.069, -0.587]}
  - {shape: {box: [0.137, 0.834, 0.300]}, pose: [0.069, 0.241]}
