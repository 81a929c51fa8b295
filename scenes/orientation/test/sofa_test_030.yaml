# sofa_test_030: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000031: agent_radius=0.110 box=0.813x0.278 doorway=0.341 wall=0.291 yaw=1.632 rooms=1.624+1.713x1.624
# feasible by reference: reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1828652 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.776 m along y, more than the 0.341 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.897 m) puts it wholly past the wall
# reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1828652 nodes expanded)
name: sofa_test_030
bounds: [-2.154, -0.962, 1.774, 0.962]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.265, -0.540]
object: {name: bar, shape: {box: [0.813, 0.278, 0.100]}, start: [0.812, 0.062, -1.632], mass: 0.3}
goal: {center: [-1.047, -0.126], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.828, 0.100, 0.300]}, pose: [-0.190, -0.862]}
  - {shape: {box: [3.828, 0.100, 0.300]}, pose: [-0.190, 0.862]}
  - {shape: {box: [0.100, 1.624, 0.300]}, pose: [1.674, 0.000]}
  - {shape: {box: [0.100, 1.624, 0.300]}, pose: [-2.054, 0.000]}
  - {shape: {box: [0.291, 0.516, 0.300]}, pose: [-0.146, -0.554]}
  - {shape: {box: [0.291, 0.768, 0.300]}, pose: [-0.146, 0.428]}
