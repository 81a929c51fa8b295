# sofa_test3_006: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000006: agent_radius=0.210 box=0.560x0.247 doorway=0.460 wall=0.171 yaw=1.713 rooms=1.572+1.460x1.572
# feasible by reference: reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 1780334 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.651 m) puts it wholly past the wall
# reference: a way with grasp end+, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 1780334 nodes expanded)
name: sofa_test3_006
bounds: [-1.722, -0.936, 1.781, 0.936]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.279, -0.317]
object: {name: bar, shape: {box: [0.560, 0.247, 0.100]}, start: [-0.786, 0.145, -1.713], mass: 0.3}
goal: {center: [0.801, 0.002], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.403, 0.100, 0.300]}, pose: [0.029, 0.836]}
  - {shape: {box: [3.403, 0.100, 0.300]}, pose: [0.029, -0.836]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [-1.622, -0.000]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [1.681, -0.000]}
  - {shape: {box: [0.171, 0.554, 0.300]}, pose: [0.086, 0.509]}
  - {shape: {box: [0.171, 0.558, 0.300]}, pose: [0.086, -0.507]}
