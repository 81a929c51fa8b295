# sofa_test3_033: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000034: agent_radius=0.240 box=0.620x0.309 doorway=0.520 wall=0.238 yaw=1.387 rooms=1.760+1.520x1.760
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2157664 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.748 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2157664 nodes expanded)
name: sofa_test3_033
bounds: [-1.910, -1.030, 1.908, 1.030]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-1.353, -0.470]
object: {name: bar, shape: {box: [0.620, 0.309, 0.100]}, start: [-0.880, 0.054, -1.387], mass: 0.3}
goal: {center: [0.898, -0.013], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.718, 0.100, 0.300]}, pose: [-0.001, 0.930]}
  - {shape: {box: [3.718, 0.100, 0.300]}, pose: [-0.001, -0.930]}
  - {shape: {box: [0.100, 1.760, 0.300]}, pose: [-1.810, -0.000]}
  - {shape: {box: [0.100, 1.760, 0.300]}, pose: [1.808, -0.000]}
  - {shape: {box: [0.238, 0.633, 0.300]}, pose: [0.119, 0.564]}
  - {shape: {box: [0.238, 0.607, 0.300]}, pose: [0.119, -0.577]}
