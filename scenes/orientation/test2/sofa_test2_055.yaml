# sofa_test2_055: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000056: agent_radius=0.200 box=0.540x0.250 doorway=0.440 wall=0.126 yaw=1.587 rooms=1.550+1.440x1.550
# feasible by reference: reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1798833 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.596 m) puts it wholly past the wall
# reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1798833 nodes expanded)
name: sofa_test2_055
bounds: [-1.716, -0.925, 1.700, 0.925]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.264, 0.385]
object: {name: bar, shape: {box: [0.540, 0.250, 0.100]}, start: [0.775, -0.288, -1.587], mass: 0.3}
goal: {center: [-0.746, -0.268], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.316, 0.100, 0.300]}, pose: [-0.008, -0.825]}
  - {shape: {box: [3.316, 0.100, 0.300]}, pose: [-0.008, 0.825]}
  - {shape: {box: [0.100, 1.550, 0.300]}, pose: [1.600, 0.000]}
  - {shape: {box: [0.100, 1.550, 0.300]}, pose: [-1.616, 0.000]}
  - {shape: {box: [0.126, 0.287, 0.300]}, pose: [-0.063, -0.632]}
  - {shape: {box: [0.126, 0.823, 0.300]}, pose: [-0.063, 0.364]}
