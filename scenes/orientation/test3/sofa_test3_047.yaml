# sofa_test3_047: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000048: agent_radius=0.180 box=0.522x0.280 doorway=0.400 wall=0.199 yaw=1.603 rooms=1.558+1.422x1.558
# feasible by reference: reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1911791 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.499 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.660 m) puts it wholly past the wall
# reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1911791 nodes expanded)
name: sofa_test3_047
bounds: [-1.771, -0.929, 1.708, 0.929]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [1.293, 0.083]
object: {name: bar, shape: {box: [0.522, 0.280, 0.100]}, start: [0.779, 0.373, 1.603], mass: 0.3}
goal: {center: [-0.810, -0.403], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.379, 0.100, 0.300]}, pose: [-0.031, 0.829]}
  - {shape: {box: [3.379, 0.100, 0.300]}, pose: [-0.031, -0.829]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [1.608, -0.000]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [-1.671, -0.000]}
  - {shape: {box: [0.199, 0.982, 0.300]}, pose: [-0.100, 0.288]}
  - {shape: {box: [0.199, 0.176, 0.300]}, pose: [-0.100, -0.691]}
