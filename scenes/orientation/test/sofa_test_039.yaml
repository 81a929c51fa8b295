# sofa_test_039: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000040: agent_radius=0.140 box=0.959x0.333 doorway=0.420 wall=0.201 yaw=1.496 rooms=1.848+1.859x1.848
# feasible by reference: reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 2201081 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.916 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.881 m) puts it wholly past the wall
# reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 2201081 nodes expanded)
name: sofa_test_039
bounds: [-1.998, -1.074, 2.210, 1.074]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.102, -0.599]
object: {name: bar, shape: {box: [0.959, 0.333, 0.100]}, start: [-0.924, 0.126, 1.496], mass: 0.3}
goal: {center: [1.031, -0.116], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.108, 0.100, 0.300]}, pose: [0.106, -0.974]}
  - {shape: {box: [4.108, 0.100, 0.300]}, pose: [0.106, 0.974]}
  - {shape: {box: [0.100, 1.848, 0.300]}, pose: [-1.898, 0.000]}
  - {shape: {box: [0.100, 1.848, 0.300]}, pose: [2.110, 0.000]}
  - {shape: {box: [0.201, 0.598, 0.300]}, pose: [0.101, -0.625]}
  - {shape: {box: [0.201, 0.830, 0.300]}, pose: [0.101, 0.509]}
