# sofa_test3_012: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000012: agent_radius=0.220 box=0.580x0.236 doorway=0.480 wall=0.156 yaw=1.617 rooms=1.580+1.480x1.580
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1755942 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.646 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1755942 nodes expanded)
name: sofa_test3_012
bounds: [-1.786, -0.940, 1.730, 0.940]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [0.383, -0.197]
object: {name: bar, shape: {box: [0.580, 0.236, 0.100]}, start: [0.790, 0.236, -1.617], mass: 0.3}
goal: {center: [-0.796, -0.047], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.416, 0.100, 0.300]}, pose: [-0.028, -0.840]}
  - {shape: {box: [3.416, 0.100, 0.300]}, pose: [-0.028, 0.840]}
  - {shape: {box: [0.100, 1.580, 0.300]}, pose: [1.630, 0.000]}
  - {shape: {box: [0.100, 1.580, 0.300]}, pose: [-1.686, 0.000]}
  - {shape: {box: [0.156, 0.503, 0.300]}, pose: [-0.078, -0.539]}
  - {shape: {box: [0.156, 0.597, 0.300]}, pose: [-0.078, 0.492]}
