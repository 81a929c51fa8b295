# sofa_test2_066: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000068: agent_radius=0.110 box=0.414x0.224 doorway=0.314 wall=0.110 yaw=1.819 rooms=1.286+1.314x1.286
# feasible by reference: reference: a way with grasp end+, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 1486605 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.395 m along y, more than the 0.314 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.517 m) puts it wholly past the wall
# reference: a way with grasp end+, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 1486605 nodes expanded)
name: sofa_test2_066
bounds: [-1.436, -0.793, 1.574, 0.793]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.932, 0.471]
object: {name: bar, shape: {box: [0.414, 0.224, 0.100]}, start: [-0.643, -0.059, 1.819], mass: 0.3}
goal: {center: [0.667, 0.051], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.910, 0.100, 0.300]}, pose: [0.069, -0.693]}
  - {shape: {box: [2.910, 0.100, 0.300]}, pose: [0.069, 0.693]}
  - {shape: {box: [0.100, 1.286, 0.300]}, pose: [-1.336, 0.000]}
  - {shape: {box: [0.100, 1.286, 0.300]}, pose: [1.474, 0.000]}
  - {shape: {box: [0.110, 0.537, 0.300]}, pose: [0.055, -0.375]}
  - {shape: {box: [0.110, 0.435, 0.300]}, pose: [0.055, 0.426]}
