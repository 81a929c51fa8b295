# sofa_test2_003: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000003: agent_radius=0.140 box=0.746x0.333 doorway=0.429 wall=0.139 yaw=1.773 rooms=1.704+1.646x1.704
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 2111445 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.712 m along y, more than the 0.429 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.712 m) puts it wholly past the wall
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 2111445 nodes expanded)
name: sofa_test2_003
bounds: [-1.935, -1.002, 1.854, 1.002]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.773, -0.384]
object: {name: bar, shape: {box: [0.746, 0.333, 0.100]}, start: [0.852, 0.284, -1.773], mass: 0.3}
goal: {center: [-0.862, -0.310], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.689, 0.100, 0.300]}, pose: [-0.040, -0.902]}
  - {shape: {box: [3.689, 0.100, 0.300]}, pose: [-0.040, 0.902]}
  - {shape: {box: [0.100, 1.704, 0.300]}, pose: [1.754, 0.000]}
  - {shape: {box: [0.100, 1.704, 0.300]}, pose: [-1.835, 0.000]}
  - {shape: {box: [0.139, 0.328, 0.300]}, pose: [-0.070, -0.688]}
  - {shape: {box: [0.139, 0.948, 0.300]}, pose: [-0.070, 0.378]}
