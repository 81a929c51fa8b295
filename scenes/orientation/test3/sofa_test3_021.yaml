# sofa_test3_021: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000022: agent_radius=0.150 box=0.695x0.345 doorway=0.423 wall=0.102 yaw=1.403 rooms=1.710+1.595x1.710
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2157217 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.664 m along y, more than the 0.423 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.649 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2157217 nodes expanded)
name: sofa_test3_021
bounds: [-1.860, -1.005, 1.847, 1.005]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-0.425, -0.604]
object: {name: bar, shape: {box: [0.695, 0.345, 0.100]}, start: [-0.855, 0.039, -1.403], mass: 0.3}
goal: {center: [0.799, -0.081], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.607, 0.100, 0.300]}, pose: [-0.006, 0.905]}
  - {shape: {box: [3.607, 0.100, 0.300]}, pose: [-0.006, -0.905]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [-1.760, -0.000]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [1.747, -0.000]}
  - {shape: {box: [0.102, 0.724, 0.300]}, pose: [0.051, 0.493]}
  - {shape: {box: [0.102, 0.563, 0.300]}, pose: [0.051, -0.574]}
