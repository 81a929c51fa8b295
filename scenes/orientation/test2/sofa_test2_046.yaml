# sofa_test2_046: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000047: agent_radius=0.100 box=0.847x0.334 doorway=0.400 wall=0.199 yaw=1.626 rooms=1.712+1.747x1.712
# feasible by reference: reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1998074 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.809 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.823 m) puts it wholly past the wall
# reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1998074 nodes expanded)
name: sofa_test2_046
bounds: [-1.862, -1.006, 2.096, 1.006]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.472, -0.548]
object: {name: bar, shape: {box: [0.847, 0.334, 0.100]}, start: [-0.856, 0.300, -1.626], mass: 0.3}
goal: {center: [0.973, -0.372], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.858, 0.100, 0.300]}, pose: [0.117, 0.906]}
  - {shape: {box: [3.858, 0.100, 0.300]}, pose: [0.117, -0.906]}
  - {shape: {box: [0.100, 1.712, 0.300]}, pose: [-1.762, -0.000]}
  - {shape: {box: [0.100, 1.712, 0.300]}, pose: [1.996, -0.000]}
  - {shape: {box: [0.199, 1.028, 0.300]}, pose: [0.100, 0.342]}
  - {shape: {box: [0.199, 0.284, 0.300]}, pose: [0.100, -0.714]}
