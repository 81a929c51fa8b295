# sofa_test3_066: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000067: agent_radius=0.190 box=0.520x0.155 doorway=0.420 wall=0.227 yaw=1.749 rooms=1.364+1.420x1.364
# feasible by reference: reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1366122 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.687 m) puts it wholly past the wall
# reference: a way with grasp end+, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1366122 nodes expanded)
name: sofa_test3_066
bounds: [-1.797, -0.832, 1.514, 0.832]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.296, 0.382]
object: {name: bar, shape: {box: [0.520, 0.155, 0.100]}, start: [0.682, -0.161, 1.749], mass: 0.3}
goal: {center: [-0.837, 0.366], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.211, 0.100, 0.300]}, pose: [-0.141, 0.732]}
  - {shape: {box: [3.211, 0.100, 0.300]}, pose: [-0.141, -0.732]}
  - {shape: {box: [0.100, 1.364, 0.300]}, pose: [1.414, -0.000]}
  - {shape: {box: [0.100, 1.364, 0.300]}, pose: [-1.697, -0.000]}
  - {shape: {box: [0.227, 0.106, 0.300]}, pose: [-0.114, 0.629]}
  - {shape: {box: [0.227, 0.838, 0.300]}, pose: [-0.114, -0.263]}
