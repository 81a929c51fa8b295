# sofa_test2_050: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000051: agent_radius=0.250 box=0.682x0.350 doorway=0.540 wall=0.163 yaw=1.709 rooms=1.880+1.582x1.880
# feasible by reference: reference: a way with grasp end-, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 2050673 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.651 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.704 m) puts it wholly past the wall
# reference: a way with grasp end-, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 2050673 nodes expanded)
name: sofa_test2_050
bounds: [-2.030, -1.090, 1.895, 1.090]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.964, -0.619]
object: {name: bar, shape: {box: [0.682, 0.350, 0.100]}, start: [-0.940, 0.453, 1.709], mass: 0.3}
goal: {center: [0.854, -0.555], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.825, 0.100, 0.300]}, pose: [-0.067, -0.990]}
  - {shape: {box: [3.825, 0.100, 0.300]}, pose: [-0.067, 0.990]}
  - {shape: {box: [0.100, 1.880, 0.300]}, pose: [-1.930, 0.000]}
  - {shape: {box: [0.100, 1.880, 0.300]}, pose: [1.795, 0.000]}
  - {shape: {box: [0.163, 0.115, 0.300]}, pose: [0.082, -0.883]}
  - {shape: {box: [0.163, 1.225, 0.300]}, pose: [0.082, 0.327]}
