# sofa_test3_011: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000011: agent_radius=0.160 box=0.776x0.286 doorway=0.360 wall=0.251 yaw=1.530 rooms=1.682+1.676x1.682
# feasible by reference: reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1969416 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.741 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.839 m) puts it wholly past the wall
# reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 1969416 nodes expanded)
name: sofa_test3_011
bounds: [-2.077, -0.991, 1.832, 0.991]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [1.197, -0.557]
object: {name: bar, shape: {box: [0.776, 0.286, 0.100]}, start: [0.841, 0.285, 1.530], mass: 0.3}
goal: {center: [-0.989, 0.335], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.809, 0.100, 0.300]}, pose: [-0.123, 0.891]}
  - {shape: {box: [3.809, 0.100, 0.300]}, pose: [-0.123, -0.891]}
  - {shape: {box: [0.100, 1.682, 0.300]}, pose: [1.732, -0.000]}
  - {shape: {box: [0.100, 1.682, 0.300]}, pose: [-1.977, -0.000]}
  - {shape: {box: [0.251, 0.326, 0.300]}, pose: [-0.126, 0.678]}
  - {shape: {box: [0.251, 0.996, 0.300]}, pose: [-0.126, -0.343]}
