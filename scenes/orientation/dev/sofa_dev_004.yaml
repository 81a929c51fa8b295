# sofa_dev_004: orientation dev problem of `regrasp scenes --family sofa --set dev`.
# sofa seed 5: agent_radius=0.220 box=0.678x0.338 doorway=0.480 wall=0.140 yaw=1.366 rooms=1.806+1.578x1.806
# feasible by reference: reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2258429 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.647 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2258429 nodes expanded)
name: sofa_dev_004
bounds: [-1.956, -1.053, 1.868, 1.053]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-1.115, 0.370]
object: {name: bar, shape: {box: [0.678, 0.338, 0.100]}, start: [-0.903, -0.407, -1.366], mass: 0.3}
goal: {center: [0.829, 0.468], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.724, 0.100, 0.300]}, pose: [-0.044, 0.953]}
  - {shape: {box: [3.724, 0.100, 0.300]}, pose: [-0.044, -0.953]}
  - {shape: {box: [0.100, 1.806, 0.300]}, pose: [-1.856, -0.000]}
  - {shape: {box: [0.100, 1.806, 0.300]}, pose: [1.768, -0.000]}
  - {shape: {box: [0.140, 0.195, 0.300]}, pose: [0.070, 0.806]}
  - {shape: {box: [0.140, 1.131, 0.300]}, pose: [0.070, -0.338]}
