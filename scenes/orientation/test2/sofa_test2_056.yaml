# sofa_test2_056: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000058: agent_radius=0.220 box=0.580x0.205 doorway=0.480 wall=0.120 yaw=1.387 rooms=1.530+1.480x1.530
# feasible by reference: reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1382019 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.610 m) puts it wholly past the wall
# reference: a way with grasp end-, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1382019 nodes expanded)
name: sofa_test2_056
bounds: [-1.680, -0.915, 1.750, 0.915]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-0.623, 0.370]
object: {name: bar, shape: {box: [0.580, 0.205, 0.100]}, start: [-0.765, -0.388, -1.387], mass: 0.3}
goal: {center: [0.760, 0.345], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.330, 0.100, 0.300]}, pose: [0.035, 0.815]}
  - {shape: {box: [3.330, 0.100, 0.300]}, pose: [0.035, -0.815]}
  - {shape: {box: [0.100, 1.530, 0.300]}, pose: [-1.580, -0.000]}
  - {shape: {box: [0.100, 1.530, 0.300]}, pose: [1.650, -0.000]}
  - {shape: {box: [0.120, 0.180, 0.300]}, pose: [0.060, 0.675]}
  - {shape: {box: [0.120, 0.870, 0.300]}, pose: [0.060, -0.330]}
