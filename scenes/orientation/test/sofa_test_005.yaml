# sofa_test_005: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000005: agent_radius=0.210 box=0.560x0.254 doorway=0.460 wall=0.110 yaw=1.373 rooms=1.584+1.460x1.584
# feasible by reference: reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1819258 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.590 m) puts it wholly past the wall
# reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1819258 nodes expanded)
name: sofa_test_005
bounds: [-1.720, -0.942, 1.734, 0.942]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [0.358, 0.412]
object: {name: bar, shape: {box: [0.560, 0.254, 0.100]}, start: [0.792, -0.293, 1.373], mass: 0.3}
goal: {center: [-0.740, -0.011], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.354, 0.100, 0.300]}, pose: [0.007, 0.842]}
  - {shape: {box: [3.354, 0.100, 0.300]}, pose: [0.007, -0.842]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [1.634, -0.000]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [-1.620, -0.000]}
  - {shape: {box: [0.110, 0.573, 0.300]}, pose: [-0.055, 0.506]}
  - {shape: {box: [0.110, 0.551, 0.300]}, pose: [-0.055, -0.517]}
