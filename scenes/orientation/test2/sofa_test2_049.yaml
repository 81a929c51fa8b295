# sofa_test2_049: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000050: agent_radius=0.130 box=0.710x0.239 doorway=0.331 wall=0.148 yaw=1.389 rooms=1.524+1.610x1.524
# feasible by reference: reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1688143 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.678 m along y, more than the 0.331 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.703 m) puts it wholly past the wall
# reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1688143 nodes expanded)
name: sofa_test2_049
bounds: [-1.908, -0.912, 1.674, 0.912]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [1.106, 0.451]
object: {name: bar, shape: {box: [0.710, 0.239, 0.100]}, start: [0.762, -0.325, -1.389], mass: 0.3}
goal: {center: [-0.853, 0.079], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.482, 0.100, 0.300]}, pose: [-0.117, -0.812]}
  - {shape: {box: [3.482, 0.100, 0.300]}, pose: [-0.117, 0.812]}
  - {shape: {box: [0.100, 1.524, 0.300]}, pose: [1.574, 0.000]}
  - {shape: {box: [0.100, 1.524, 0.300]}, pose: [-1.808, 0.000]}
  - {shape: {box: [0.148, 0.676, 0.300]}, pose: [-0.074, -0.424]}
  - {shape: {box: [0.148, 0.518, 0.300]}, pose: [-0.074, 0.503]}
