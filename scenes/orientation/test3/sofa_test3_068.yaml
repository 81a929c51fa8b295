# sofa_test3_068: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000069: agent_radius=0.190 box=0.520x0.174 doorway=0.420 wall=0.202 yaw=1.518 rooms=1.394+1.420x1.394
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1449985 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.662 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1449985 nodes expanded)
name: sofa_test3_068
bounds: [-1.544, -0.847, 1.772, 0.847]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.153, 0.224]
object: {name: bar, shape: {box: [0.520, 0.174, 0.100]}, start: [-0.697, -0.142, 1.518], mass: 0.3}
goal: {center: [0.812, -0.373], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.216, 0.100, 0.300]}, pose: [0.114, -0.747]}
  - {shape: {box: [3.216, 0.100, 0.300]}, pose: [0.114, 0.747]}
  - {shape: {box: [0.100, 1.394, 0.300]}, pose: [-1.444, 0.000]}
  - {shape: {box: [0.100, 1.394, 0.300]}, pose: [1.672, 0.000]}
  - {shape: {box: [0.202, 0.114, 0.300]}, pose: [0.101, -0.640]}
  - {shape: {box: [0.202, 0.860, 0.300]}, pose: [0.101, 0.267]}
