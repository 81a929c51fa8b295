# sofa_test_050: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000051: agent_radius=0.230 box=0.600x0.190 doorway=0.500 wall=0.179 yaw=1.781 rooms=1.532+1.500x1.532
# feasible by reference: reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1586149 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1586149 nodes expanded)
name: sofa_test_050
bounds: [-1.682, -0.916, 1.829, 0.916]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-1.211, -0.416]
object: {name: bar, shape: {box: [0.600, 0.190, 0.100]}, start: [-0.766, 0.087, -1.781], mass: 0.3}
goal: {center: [0.829, -0.079], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.411, 0.100, 0.300]}, pose: [0.074, 0.816]}
  - {shape: {box: [3.411, 0.100, 0.300]}, pose: [0.074, -0.816]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [-1.582, -0.000]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [1.729, -0.000]}
  - {shape: {box: [0.179, 0.595, 0.300]}, pose: [0.090, 0.469]}
  - {shape: {box: [0.179, 0.437, 0.300]}, pose: [0.090, -0.548]}
