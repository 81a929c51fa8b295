# sofa_test_004: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000004: agent_radius=0.130 box=0.517x0.285 doorway=0.347 wall=0.295 yaw=1.717 rooms=1.478+1.417x1.478
# feasible by reference: reference: a way with grasp end-, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1862092 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.494 m along y, more than the 0.347 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.754 m) puts it wholly past the wall
# reference: a way with grasp end-, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1862092 nodes expanded)
name: sofa_test_004
bounds: [-1.628, -0.889, 1.862, 0.889]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.189, 0.037]
object: {name: bar, shape: {box: [0.517, 0.285, 0.100]}, start: [-0.739, 0.319, 1.717], mass: 0.3}
goal: {center: [0.904, 0.311], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.390, 0.100, 0.300]}, pose: [0.117, -0.789]}
  - {shape: {box: [3.390, 0.100, 0.300]}, pose: [0.117, 0.789]}
  - {shape: {box: [0.100, 1.478, 0.300]}, pose: [-1.528, 0.000]}
  - {shape: {box: [0.100, 1.478, 0.300]}, pose: [1.762, 0.000]}
  - {shape: {box: [0.295, 0.877, 0.300]}, pose: [0.148, -0.301]}
  - {shape: {box: [0.295, 0.255, 0.300]}, pose: [0.148, 0.612]}
