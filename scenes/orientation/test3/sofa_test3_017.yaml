# sofa_test3_017: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000018: agent_radius=0.180 box=0.500x0.180 doorway=0.400 wall=0.170 yaw=1.808 rooms=1.376+1.400x1.376
# feasible by reference: reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1456117 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.477 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.620 m) puts it wholly past the wall
# reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1456117 nodes expanded)
name: sofa_test3_017
bounds: [-1.526, -0.838, 1.720, 0.838]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-0.250, 0.135]
object: {name: bar, shape: {box: [0.500, 0.180, 0.100]}, start: [-0.688, -0.306, -1.808], mass: 0.3}
goal: {center: [0.770, -0.101], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.146, 0.100, 0.300]}, pose: [0.097, 0.738]}
  - {shape: {box: [3.146, 0.100, 0.300]}, pose: [0.097, -0.738]}
  - {shape: {box: [0.100, 1.376, 0.300]}, pose: [-1.426, -0.000]}
  - {shape: {box: [0.100, 1.376, 0.300]}, pose: [1.620, -0.000]}
  - {shape: {box: [0.170, 0.589, 0.300]}, pose: [0.085, 0.393]}
  - {shape: {box: [0.170, 0.387, 0.300]}, pose: [0.085, -0.495]}
