# sofa_test3_015: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000016: agent_radius=0.250 box=0.859x0.305 doorway=0.540 wall=0.193 yaw=1.538 rooms=1.904+1.759x1.904
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2211797 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.820 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.823 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2211797 nodes expanded)
name: sofa_test3_015
bounds: [-2.054, -1.102, 2.102, 1.102]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-1.530, -0.484]
object: {name: bar, shape: {box: [0.859, 0.305, 0.100]}, start: [-0.952, 0.336, -1.538], mass: 0.3}
goal: {center: [0.973, -0.487], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.056, 0.100, 0.300]}, pose: [0.024, 1.002]}
  - {shape: {box: [4.056, 0.100, 0.300]}, pose: [0.024, -1.002]}
  - {shape: {box: [0.100, 1.904, 0.300]}, pose: [-1.954, -0.000]}
  - {shape: {box: [0.100, 1.904, 0.300]}, pose: [2.002, -0.000]}
  - {shape: {box: [0.193, 1.169, 0.300]}, pose: [0.097, 0.368]}
  - {shape: {box: [0.193, 0.195, 0.300]}, pose: [0.097, -0.855]}
