# sofa_test_014: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000014: agent_radius=0.160 box=0.460x0.165 doorway=0.360 wall=0.129 yaw=1.857 rooms=1.296+1.360x1.296
# feasible by reference: reference: a way with grasp end+, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 1342127 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.439 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.559 m) puts it wholly past the wall
# reference: a way with grasp end+, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 1342127 nodes expanded)
name: sofa_test_014
bounds: [-1.446, -0.798, 1.639, 0.798]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-0.660, -0.309]
object: {name: bar, shape: {box: [0.460, 0.165, 0.100]}, start: [-0.648, 0.174, -1.857], mass: 0.3}
goal: {center: [0.709, -0.021], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.985, 0.100, 0.300]}, pose: [0.097, 0.698]}
  - {shape: {box: [2.985, 0.100, 0.300]}, pose: [0.097, -0.698]}
  - {shape: {box: [0.100, 1.296, 0.300]}, pose: [-1.346, -0.000]}
  - {shape: {box: [0.100, 1.296, 0.300]}, pose: [1.539, -0.000]}
  - {shape: {box: [0.129, 0.489, 0.300]}, pose: [0.065, 0.404]}
  - {shape: {box: [0.129, 0.447, 0.300]}, pose: [0.065, -0.425]}
