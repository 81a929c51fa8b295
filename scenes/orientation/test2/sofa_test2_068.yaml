# sofa_test2_068: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000070: agent_radius=0.140 box=0.528x0.222 doorway=0.320 wall=0.174 yaw=1.361 rooms=1.396+1.428x1.396
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1563597 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.504 m along y, more than the 0.320 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.638 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1563597 nodes expanded)
name: sofa_test2_068
bounds: [-1.752, -0.848, 1.546, 0.848]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.262, -0.118]
object: {name: bar, shape: {box: [0.528, 0.222, 0.100]}, start: [0.698, 0.269, -1.361], mass: 0.3}
goal: {center: [-0.788, -0.247], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.198, 0.100, 0.300]}, pose: [-0.103, -0.748]}
  - {shape: {box: [3.198, 0.100, 0.300]}, pose: [-0.103, 0.748]}
  - {shape: {box: [0.100, 1.396, 0.300]}, pose: [1.446, 0.000]}
  - {shape: {box: [0.100, 1.396, 0.300]}, pose: [-1.652, 0.000]}
  - {shape: {box: [0.174, 0.291, 0.300]}, pose: [-0.087, -0.553]}
  - {shape: {box: [0.174, 0.785, 0.300]}, pose: [-0.087, 0.306]}
