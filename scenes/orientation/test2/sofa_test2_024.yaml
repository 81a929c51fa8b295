# sofa_test2_024: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000025: agent_radius=0.190 box=0.573x0.220 doorway=0.420 wall=0.243 yaw=1.781 rooms=1.500+1.473x1.500
# feasible by reference: reference: a way with grasp end-, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1658580 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.547 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.730 m) puts it wholly past the wall
# reference: a way with grasp end-, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1658580 nodes expanded)
name: sofa_test2_024
bounds: [-1.866, -0.900, 1.650, 0.900]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.383, -0.434]
object: {name: bar, shape: {box: [0.573, 0.220, 0.100]}, start: [0.750, 0.245, 1.781], mass: 0.3}
goal: {center: [-0.880, 0.048], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.416, 0.100, 0.300]}, pose: [-0.108, 0.800]}
  - {shape: {box: [3.416, 0.100, 0.300]}, pose: [-0.108, -0.800]}
  - {shape: {box: [0.100, 1.500, 0.300]}, pose: [1.550, -0.000]}
  - {shape: {box: [0.100, 1.500, 0.300]}, pose: [-1.766, -0.000]}
  - {shape: {box: [0.243, 0.492, 0.300]}, pose: [-0.122, 0.504]}
  - {shape: {box: [0.243, 0.588, 0.300]}, pose: [-0.122, -0.456]}
