# sofa_test3_005: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000005: agent_radius=0.250 box=0.640x0.238 doorway=0.540 wall=0.187 yaw=1.742 rooms=1.668+1.540x1.668
# feasible by reference: reference: a way with grasp end-, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 1842764 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.707 m) puts it wholly past the wall
# reference: a way with grasp end-, 26 yaw step(s) of 2.5 deg (grid 0.020 m, 1842764 nodes expanded)
name: sofa_test3_005
bounds: [-1.877, -0.984, 1.818, 0.984]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [1.330, 0.432]
object: {name: bar, shape: {box: [0.640, 0.238, 0.100]}, start: [0.834, -0.040, -1.742], mass: 0.3}
goal: {center: [-0.857, -0.078], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.595, 0.100, 0.300]}, pose: [-0.030, -0.884]}
  - {shape: {box: [3.595, 0.100, 0.300]}, pose: [-0.030, 0.884]}
  - {shape: {box: [0.100, 1.668, 0.300]}, pose: [1.718, 0.000]}
  - {shape: {box: [0.100, 1.668, 0.300]}, pose: [-1.777, 0.000]}
  - {shape: {box: [0.187, 0.486, 0.300]}, pose: [-0.094, -0.591]}
  - {shape: {box: [0.187, 0.642, 0.300]}, pose: [-0.094, 0.513]}
