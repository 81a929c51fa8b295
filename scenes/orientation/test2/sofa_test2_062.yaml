# sofa_test2_062: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000064: agent_radius=0.170 box=0.565x0.211 doorway=0.380 wall=0.220 yaw=1.473 rooms=1.448+1.465x1.448
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1587222 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.540 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.702 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1587222 nodes expanded)
name: sofa_test2_062
bounds: [-1.835, -0.874, 1.598, 0.874]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [0.531, -0.310]
object: {name: bar, shape: {box: [0.565, 0.211, 0.100]}, start: [0.724, 0.181, -1.473], mass: 0.3}
goal: {center: [-0.852, 0.170], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.333, 0.100, 0.300]}, pose: [-0.119, -0.774]}
  - {shape: {box: [3.333, 0.100, 0.300]}, pose: [-0.119, 0.774]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [1.498, 0.000]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [-1.735, 0.000]}
  - {shape: {box: [0.220, 0.704, 0.300]}, pose: [-0.110, -0.372]}
  - {shape: {box: [0.220, 0.364, 0.300]}, pose: [-0.110, 0.542]}
