# sofa_test_011: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000011: agent_radius=0.240 box=0.620x0.334 doorway=0.520 wall=0.203 yaw=1.592 rooms=1.804+1.520x1.804
# feasible by reference: reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2258893 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.713 m) puts it wholly past the wall
# reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2258893 nodes expanded)
name: sofa_test_011
bounds: [-1.954, -1.052, 1.873, 1.052]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.467, 0.350]
object: {name: bar, shape: {box: [0.620, 0.334, 0.100]}, start: [-0.902, -0.316, -1.592], mass: 0.3}
goal: {center: [0.863, 0.263], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [-0.040, 0.952]}
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [-0.040, -0.952]}
  - {shape: {box: [0.100, 1.804, 0.300]}, pose: [-1.854, -0.000]}
  - {shape: {box: [0.100, 1.804, 0.300]}, pose: [1.773, -0.000]}
  - {shape: {box: [0.203, 0.379, 0.300]}, pose: [0.102, 0.713]}
  - {shape: {box: [0.203, 0.905, 0.300]}, pose: [0.102, -0.450]}
