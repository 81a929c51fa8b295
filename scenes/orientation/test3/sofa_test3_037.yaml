# sofa_test3_037: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000038: agent_radius=0.150 box=0.440x0.238 doorway=0.340 wall=0.134 yaw=1.406 rooms=1.392+1.340x1.392
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1643744 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.420 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.554 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1643744 nodes expanded)
name: sofa_test3_037
bounds: [-1.624, -0.846, 1.542, 0.846]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [0.580, 0.447]
object: {name: bar, shape: {box: [0.440, 0.238, 0.100]}, start: [0.696, -0.101, -1.406], mass: 0.3}
goal: {center: [-0.704, 0.116], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.066, 0.100, 0.300]}, pose: [-0.041, -0.746]}
  - {shape: {box: [3.066, 0.100, 0.300]}, pose: [-0.041, 0.746]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [1.442, 0.000]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [-1.524, 0.000]}
  - {shape: {box: [0.134, 0.642, 0.300]}, pose: [-0.067, -0.375]}
  - {shape: {box: [0.134, 0.410, 0.300]}, pose: [-0.067, 0.491]}
