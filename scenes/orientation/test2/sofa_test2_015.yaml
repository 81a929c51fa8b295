# sofa_test2_015: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000016: agent_radius=0.220 box=0.610x0.342 doorway=0.480 wall=0.229 yaw=1.676 rooms=1.778+1.510x1.778
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2313631 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.583 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.734 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2313631 nodes expanded)
name: sofa_test2_015
bounds: [-1.928, -1.039, 1.889, 1.039]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-0.541, -0.451]
object: {name: bar, shape: {box: [0.610, 0.342, 0.100]}, start: [-0.889, 0.179, -1.676], mass: 0.3}
goal: {center: [0.884, 0.192], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.717, 0.100, 0.300]}, pose: [-0.019, 0.939]}
  - {shape: {box: [3.717, 0.100, 0.300]}, pose: [-0.019, -0.939]}
  - {shape: {box: [0.100, 1.778, 0.300]}, pose: [-1.828, -0.000]}
  - {shape: {box: [0.100, 1.778, 0.300]}, pose: [1.789, -0.000]}
  - {shape: {box: [0.229, 0.457, 0.300]}, pose: [0.115, 0.661]}
  - {shape: {box: [0.229, 0.841, 0.300]}, pose: [0.115, -0.469]}
