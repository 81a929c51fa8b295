# sofa_test3_061: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000062: agent_radius=0.180 box=0.500x0.242 doorway=0.400 wall=0.193 yaw=1.702 rooms=1.480+1.400x1.480
# feasible by reference: reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1692656 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.477 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.643 m) puts it wholly past the wall
# reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1692656 nodes expanded)
name: sofa_test3_061
bounds: [-1.743, -0.890, 1.630, 0.890]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [0.775, -0.371]
object: {name: bar, shape: {box: [0.500, 0.242, 0.100]}, start: [0.740, 0.225, 1.702], mass: 0.3}
goal: {center: [-0.793, -0.258], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.273, 0.100, 0.300]}, pose: [-0.056, 0.790]}
  - {shape: {box: [3.273, 0.100, 0.300]}, pose: [-0.056, -0.790]}
  - {shape: {box: [0.100, 1.480, 0.300]}, pose: [1.530, -0.000]}
  - {shape: {box: [0.100, 1.480, 0.300]}, pose: [-1.643, -0.000]}
  - {shape: {box: [0.193, 0.798, 0.300]}, pose: [-0.097, 0.341]}
  - {shape: {box: [0.193, 0.282, 0.300]}, pose: [-0.097, -0.599]}
