# sofa_test2_064: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000066: agent_radius=0.160 box=0.672x0.251 doorway=0.360 wall=0.201 yaw=1.416 rooms=1.562+1.572x1.562
# feasible by reference: reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1726792 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.642 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.737 m) puts it wholly past the wall
# reference: a way with grasp end-, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 1726792 nodes expanded)
name: sofa_test2_064
bounds: [-1.712, -0.931, 1.923, 0.931]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-1.321, -0.090]
object: {name: bar, shape: {box: [0.672, 0.251, 0.100]}, start: [-0.781, 0.202, 1.416], mass: 0.3}
goal: {center: [0.887, -0.340], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.535, 0.100, 0.300]}, pose: [0.106, -0.831]}
  - {shape: {box: [3.535, 0.100, 0.300]}, pose: [0.106, 0.831]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [-1.612, 0.000]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [1.823, 0.000]}
  - {shape: {box: [0.201, 0.261, 0.300]}, pose: [0.101, -0.651]}
  - {shape: {box: [0.201, 0.941, 0.300]}, pose: [0.101, 0.311]}
