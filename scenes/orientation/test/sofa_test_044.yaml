# sofa_test_044: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000045: agent_radius=0.200 box=0.812x0.292 doorway=0.440 wall=0.157 yaw=1.752 rooms=1.776+1.712x1.776
# feasible by reference: reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2067282 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.775 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.763 m) puts it wholly past the wall
# reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2067282 nodes expanded)
name: sofa_test_044
bounds: [-1.926, -1.038, 2.019, 1.038]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.344, -0.459]
object: {name: bar, shape: {box: [0.812, 0.292, 0.100]}, start: [-0.888, 0.203, 1.752], mass: 0.3}
goal: {center: [0.913, -0.078], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.845, 0.100, 0.300]}, pose: [0.046, -0.938]}
  - {shape: {box: [3.845, 0.100, 0.300]}, pose: [0.046, 0.938]}
  - {shape: {box: [0.100, 1.776, 0.300]}, pose: [-1.826, 0.000]}
  - {shape: {box: [0.100, 1.776, 0.300]}, pose: [1.919, 0.000]}
  - {shape: {box: [0.157, 0.590, 0.300]}, pose: [0.079, -0.593]}
  - {shape: {box: [0.157, 0.746, 0.300]}, pose: [0.079, 0.515]}
