# sofa_test_035: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000036: agent_radius=0.240 box=0.620x0.279 doorway=0.520 wall=0.297 yaw=1.837 rooms=1.710+1.520x1.710
# feasible by reference: reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1711041 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.807 m) puts it wholly past the wall
# reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1711041 nodes expanded)
name: sofa_test_035
bounds: [-1.860, -1.005, 1.967, 1.005]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.504, 0.331]
object: {name: bar, shape: {box: [0.620, 0.279, 0.100]}, start: [-0.855, -0.355, -1.837], mass: 0.3}
goal: {center: [0.957, -0.489], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [0.053, 0.905]}
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [0.053, -0.905]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [-1.760, -0.000]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [1.867, -0.000]}
  - {shape: {box: [0.297, 1.084, 0.300]}, pose: [0.149, 0.313]}
  - {shape: {box: [0.297, 0.106, 0.300]}, pose: [0.149, -0.802]}
