# sofa_test2_059: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000061: agent_radius=0.130 box=0.400x0.155 doorway=0.300 wall=0.151 yaw=1.752 rooms=1.200+1.300x1.200
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1286157 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.382 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.551 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1286157 nodes expanded)
name: sofa_test2_059
bounds: [-1.350, -0.750, 1.601, 0.750]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.000, -0.106]
object: {name: bar, shape: {box: [0.400, 0.155, 0.100]}, start: [-0.600, 0.309, -1.752], mass: 0.3}
goal: {center: [0.701, -0.228], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.851, 0.100, 0.300]}, pose: [0.126, 0.650]}
  - {shape: {box: [2.851, 0.100, 0.300]}, pose: [0.126, -0.650]}
  - {shape: {box: [0.100, 1.200, 0.300]}, pose: [-1.250, -0.000]}
  - {shape: {box: [0.100, 1.200, 0.300]}, pose: [1.501, -0.000]}
  - {shape: {box: [0.151, 0.678, 0.300]}, pose: [0.076, 0.261]}
  - {shape: {box: [0.151, 0.222, 0.300]}, pose: [0.076, -0.489]}
