# sofa_test2_010: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000010: agent_radius=0.230 box=0.600x0.208 doorway=0.500 wall=0.110 yaw=1.596 rooms=1.562+1.500x1.562
# feasible by reference: reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1647056 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.610 m) puts it wholly past the wall
# reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1647056 nodes expanded)
name: sofa_test2_010
bounds: [-1.760, -0.931, 1.712, 0.931]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [1.075, 0.259]
object: {name: bar, shape: {box: [0.600, 0.208, 0.100]}, start: [0.781, -0.379, 1.596], mass: 0.3}
goal: {center: [-0.760, 0.393], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.372, 0.100, 0.300]}, pose: [-0.024, 0.831]}
  - {shape: {box: [3.372, 0.100, 0.300]}, pose: [-0.024, -0.831]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [1.612, -0.000]}
  - {shape: {box: [0.100, 1.562, 0.300]}, pose: [-1.660, -0.000]}
  - {shape: {box: [0.110, 0.138, 0.300]}, pose: [-0.055, 0.712]}
  - {shape: {box: [0.110, 0.924, 0.300]}, pose: [-0.055, -0.319]}
